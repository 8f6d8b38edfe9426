// avr_bench: runs an AccelCal firmware .elf in simavr (an ATmega328P at 16 MHz) with a model
// of its accelerometer on the TWI bus, fed by a samples CSV, and the UART on a pty, so the real
// `accelcal record --port LINK` reads it as it would read an Arduino (docs/firmware.md).
//
//   avr_bench --elf FILE --part mpu6050|adxl345|lis3dh --samples CSV --link PATH
//             [--duration S] [--lead S] [--presented FILE] [--no-sensor] [--wrong-id]
//             [--hold S] [--wait S] [--transcript FILE] [--odr-scale F] [--absent FROM:TO]
//
// --presented FILE: one line per sample the firmware read: presented_t and read_t (simulated s
// at which the part made the sample and the firmware read it), csv_row (0-based data row of the
// samples CSV), ex,ey,ez in the part's configured counts[, temp_raw: the MPU-6050's TEMP_OUT].
// --transcript FILE: every byte the firmware sent. --hold S: after the run, keep the pty open S
// more wall seconds (or until SIGTERM) for the reader to drain it. The simulation starts when a
// reader opens the pty (--wait S: at most S wall seconds, default 60). --odr-scale F: the
// part's clock runs F times its nominal rate (a part out of its ODR tolerance: 1.5 makes samples
// come faster than the firmware expects, to test its drop count). --absent FROM:TO: the part is
// unpowered from FROM to TO simulated s (no answer, no samples) and comes back reset.
//
// Time: the simulated clock is the AVR's cycle count / 16e6 (s). The CSV's time is the simulated
// time minus --lead (s, default 0.5): CSV time 0 is presented at simulated time `lead`, and
// before it the CSV's first row is in force. The firmware's t_us counts from its own start, about
// 0.5 ms after simulated time 0 (its C start-up), so a recorded t (s) is the CSV's t + lead. The
// value presented at simulated time t is the CSV row in force then (the last with t_csv <= t -
// lead), in raw counts at the part's nominal scale (mpu6050 16384, adxl345 256, lis3dh 1000 per g),
// converted to the range/resolution the firmware configured. The MPU-6050's TEMP_OUT is
// (temp_c - 36.53) × 340 of the row's temp_c (25 °C for a CSV without one).
//
// Prints to stdout: "avr_bench: offset: csv_t = simulated_t - LEAD s" at the start, and at the
// end the samples presented, the ones overwritten unread, and the speed in simulated s per
// wall s. Exit 0 when the simulation ran its duration, 1 on a crash, 2 on bad arguments.
extern "C" {
#include <avr_twi.h>
#include <avr_uart.h>
#include <sim_avr.h>
#include <sim_elf.h>
#include <sim_irq.h>
}

#include <array>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <poll.h>
#include <sstream>
#include <string>
#include <termios.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace {

constexpr double kCpuHz = 16e6;

// ---------------------------------------------------------------------------------------------
// The samples the sensor presents.

struct Row
{
    double t = 0.0;              // s, the CSV's clock
    std::array<double, 3> e{};   // raw counts at the part's nominal scale
    double tempC = std::nan(""); // °C, NaN when the CSV has none
};

bool readSamples(const std::string &path, std::vector<Row> &rows, std::string &why)
{
    std::ifstream in(path);
    if (!in) {
        why = "cannot open " + path;
        return false;
    }
    std::string line;
    int lineNo = 0;
    while (std::getline(in, line)) {
        ++lineNo;
        if (!line.empty() && line.back() == '\r')
            line.pop_back();
        if (line.empty() || line[0] == '#' || line[0] == 't')
            continue; // comments, the header
        std::vector<std::string> f;
        std::stringstream ss(line);
        std::string item;
        while (std::getline(ss, item, ','))
            f.push_back(item);
        if (f.size() < 4) {
            why = path + ":" + std::to_string(lineNo) + ": fewer than 4 fields";
            return false;
        }
        Row r;
        char *end = nullptr;
        r.t = std::strtod(f[0].c_str(), &end);
        for (int i = 0; i < 3; ++i)
            r.e[static_cast<std::size_t>(i)] =
                std::strtod(f[static_cast<std::size_t>(i) + 1].c_str(), &end);
        if (f.size() >= 5 && !f[4].empty())
            r.tempC = std::strtod(f[4].c_str(), &end);
        if (!rows.empty() && r.t <= rows.back().t) {
            why = path + ":" + std::to_string(lineNo) + ": time does not increase";
            return false;
        }
        rows.push_back(r);
    }
    if (rows.empty()) {
        why = path + ": no samples";
        return false;
    }
    return true;
}

std::int16_t saturate(double v, double lo, double hi)
{
    return static_cast<std::int16_t>(std::lround(std::fmin(std::fmax(v, lo), hi)));
}

// ---------------------------------------------------------------------------------------------
// The register models. Each part has 128 registers addressed by a pointer that the first byte
// written after SLA+W sets; reads and further writes move it on.

class Sensor
{
public:
    virtual ~Sensor() = default;
    Sensor() = default;
    Sensor(const Sensor &) = delete;
    Sensor &operator=(const Sensor &) = delete;

    virtual std::uint8_t address() const = 0;
    virtual void reset() = 0;
    // Sets the register pointer from the first byte of a write (LIS3DH: bit 7 auto-increment).
    virtual void setPointer(std::uint8_t sub)
    {
        m_ptr = static_cast<std::uint8_t>(sub & 0x7F);
        m_autoInc = true;
    }
    // One byte written at the pointer (each part refuses its read-only registers, then store()s).
    virtual void writeRegister(std::uint8_t reg, std::uint8_t v) = 0;
    // One byte read at the pointer; `dataRead` is set when it was an output register.
    virtual std::uint8_t readRegister(std::uint8_t reg) { return m_reg[reg]; }
    // The sample period the configuration asks for, in CPU cycles; 0 while not measuring.
    virtual std::uint64_t periodCycles() const = 0;
    // Puts a new sample (at nominal scale) into the output registers and sets data-ready.
    virtual void present(const Row &r) = 0;
    // The output registers were read in a transaction that just ended.
    virtual void dataWasRead() = 0;
    // The values last presented, in the part's configured counts (for --presented).
    std::array<std::int32_t, 3> shown{};
    std::int32_t shownTemp = 0;
    bool hasTemp = false;
    // Samples replaced in the output registers before the firmware read them, counted from
    // its first read of the outputs on (the samples a part makes while the firmware still
    // configures it are nobody's loss), whatever the part's own flags say: an MPU-6050 read
    // status first and data next gets a newer sample without any flag.
    std::uint64_t overwritten = 0;
    bool streaming = false;
    bool outputsRead = true; // the sample in the output registers was read
    void beforePresent()
    {
        if (streaming && !outputsRead)
            ++overwritten;
        outputsRead = false;
    }

    std::uint8_t pointer() const { return m_ptr; }
    void advance()
    {
        if (m_autoInc)
            m_ptr = static_cast<std::uint8_t>((m_ptr + 1) & 0x7F);
    }
    // The configuration changed the period: the bench re-arms its timer.
    bool periodChanged = false;

protected:
    // Writes a register the firmware may write; a write that changes the output data rate
    // re-arms the bench's timer (periodChanged).
    void store(std::uint8_t reg, std::uint8_t v)
    {
        const std::uint64_t before = periodCycles();
        m_reg[reg] = v;
        if (periodCycles() != before)
            periodChanged = true;
    }

    std::array<std::uint8_t, 128> m_reg{};
    std::uint8_t m_ptr = 0;
    bool m_autoInc = true;
};

// InvenSense MPU-6050 register map rev. 4.2.
class Mpu6050 : public Sensor
{
public:
    explicit Mpu6050(bool wrongId) : m_wrongId(wrongId)
    {
        hasTemp = true;
        reset();
    }
    std::uint8_t address() const override { return 0x68; }
    void reset() override
    {
        m_reg.fill(0);
        m_reg[0x6B] = 0x40;                    // PWR_MGMT_1: SLEEP
        m_reg[0x75] = m_wrongId ? 0x72 : 0x68; // WHO_AM_I
        periodChanged = true;
    }
    void writeRegister(std::uint8_t reg, std::uint8_t v) override
    {
        if (reg == 0x75 || reg == 0x3A || (reg >= 0x3B && reg <= 0x48))
            return; // read-only
        if (reg == 0x6B && (v & 0x80)) {
            reset(); // DEVICE_RESET
            return;
        }
        store(reg, v);
    }
    std::uint8_t readRegister(std::uint8_t reg) override
    {
        const std::uint8_t v = m_reg[reg];
        if (reg == 0x3A)
            m_reg[0x3A] = static_cast<std::uint8_t>(v & ~0x01); // DATA_RDY clears on read
        return v;
    }
    std::uint64_t periodCycles() const override
    {
        if (m_reg[0x6B] & 0x40)
            return 0; // asleep: no samples, outputs stay as they are (0 after reset)
        const std::uint8_t dlpf = m_reg[0x1A] & 0x07;
        const double gyroHz = (dlpf == 0 || dlpf == 7) ? 8000.0 : 1000.0;
        const double hz = gyroHz / (1.0 + m_reg[0x19]);
        // The accelerometer itself updates at 1 kHz at most (RM §4.2): faster rates repeat it.
        return static_cast<std::uint64_t>(std::llround(kCpuHz / std::fmin(hz, 1000.0)));
    }
    void present(const Row &r) override
    {
        const int afs = (m_reg[0x1C] >> 3) & 0x03;
        for (int i = 0; i < 3; ++i) {
            const double c = r.e[static_cast<std::size_t>(i)] / static_cast<double>(1 << afs);
            const std::int16_t v = saturate(c, -32768.0, 32767.0);
            shown[static_cast<std::size_t>(i)] = v;
            m_reg[static_cast<std::size_t>(0x3B + 2 * i)] = static_cast<std::uint8_t>(v >> 8);
            m_reg[static_cast<std::size_t>(0x3C + 2 * i)] = static_cast<std::uint8_t>(v & 0xFF);
        }
        const double tc = std::isnan(r.tempC) ? 25.0 : r.tempC;
        const std::int16_t t = saturate((tc - 36.53) * 340.0, -32768.0, 32767.0);
        shownTemp = t;
        m_reg[0x41] = static_cast<std::uint8_t>(t >> 8);
        m_reg[0x42] = static_cast<std::uint8_t>(t & 0xFF);
        // The MPU-6050 has no overrun flag outside its FIFO.
        m_reg[0x3A] = static_cast<std::uint8_t>(m_reg[0x3A] | 0x01);
    }
    void dataWasRead() override {} // DATA_RDY clears when INT_STATUS is read, not the data

private:
    bool m_wrongId;
};

// Analog Devices ADXL345 data sheet rev. E, Table 19.
class Adxl345 : public Sensor
{
public:
    explicit Adxl345(bool wrongId) : m_wrongId(wrongId) { reset(); }
    std::uint8_t address() const override { return 0x53; }
    void reset() override
    {
        m_reg.fill(0);
        m_reg[0x00] = m_wrongId ? 0xE6 : 0xE5; // DEVID
        m_reg[0x2C] = 0x0A;                    // BW_RATE: 100 Hz
        m_reg[0x30] = 0x02;                    // INT_SOURCE: Watermark (bypass mode)
        periodChanged = true;
    }
    void writeRegister(std::uint8_t reg, std::uint8_t v) override
    {
        if (reg == 0x00 || reg == 0x30 || (reg >= 0x32 && reg <= 0x37) || reg == 0x39)
            return; // read-only
        store(reg, v);
    }
    std::uint8_t readRegister(std::uint8_t reg) override { return m_reg[reg]; }
    std::uint64_t periodCycles() const override
    {
        if (!(m_reg[0x2D] & 0x08))
            return 0; // standby
        const int code = m_reg[0x2C] & 0x0F;
        const double hz = 3200.0 / std::ldexp(1.0, 15 - code); // DS Table 7: 3200 Hz at 1111
        return static_cast<std::uint64_t>(std::llround(kCpuHz / hz));
    }
    void present(const Row &r) override
    {
        const int range = m_reg[0x31] & 0x03;
        const bool fullRes = (m_reg[0x31] & 0x08) != 0;
        // Full resolution: 256 LSB/g at every range, 10 to 13 bits; otherwise 10 bits whose
        // LSB doubles with each range step.
        const double scale = fullRes ? 1.0 : 1.0 / static_cast<double>(1 << range);
        const double limit = fullRes ? static_cast<double>(512 << range) : 512.0;
        for (int i = 0; i < 3; ++i) {
            const std::int16_t v =
                saturate(r.e[static_cast<std::size_t>(i)] * scale, -limit, limit - 1.0);
            shown[static_cast<std::size_t>(i)] = v;
            const auto u = static_cast<std::uint16_t>(v);
            m_reg[static_cast<std::size_t>(0x32 + 2 * i)] = static_cast<std::uint8_t>(u & 0xFF);
            m_reg[static_cast<std::size_t>(0x33 + 2 * i)] = static_cast<std::uint8_t>(u >> 8);
        }
        if (m_reg[0x30] & 0x80)
            m_reg[0x30] = static_cast<std::uint8_t>(m_reg[0x30] | 0x01); // Overrun
        m_reg[0x30] = static_cast<std::uint8_t>(m_reg[0x30] | 0x80);     // DATA_READY
    }
    void dataWasRead() override { m_reg[0x30] = static_cast<std::uint8_t>(m_reg[0x30] & ~0x81); }

private:
    bool m_wrongId;
};

// ST LIS3DH data sheet DocID17530 rev. 2, Table 17.
class Lis3dh : public Sensor
{
public:
    explicit Lis3dh(bool wrongId) : m_wrongId(wrongId) { reset(); }
    std::uint8_t address() const override { return 0x18; }
    void reset() override
    {
        m_reg.fill(0);
        m_reg[0x0F] = m_wrongId ? 0x32 : 0x33; // WHO_AM_I
        m_reg[0x1E] = 0x10;                    // CTRL_REG0
        m_reg[0x20] = 0x07;                    // CTRL_REG1: power-down, XYZ enabled
        periodChanged = true;
    }
    void setPointer(std::uint8_t sub) override
    {
        m_ptr = static_cast<std::uint8_t>(sub & 0x7F);
        m_autoInc = (sub & 0x80) != 0; // DS §6.1.1: the MSB of SUB asks for auto-increment
    }
    void writeRegister(std::uint8_t reg, std::uint8_t v) override
    {
        if (reg == 0x0F || (reg >= 0x27 && reg <= 0x2D))
            return; // read-only
        store(reg, v);
    }
    std::uint8_t readRegister(std::uint8_t reg) override { return m_reg[reg]; }
    std::uint64_t periodCycles() const override
    {
        static const double kHz[16] = {0,    1,    10, 25, 50, 100, 200, 400,
                                       1600, 1344, 0,  0,  0,  0,   0,   0};
        const double hz = kHz[m_reg[0x20] >> 4];
        if (hz <= 0.0 || (m_reg[0x20] & 0x07) == 0)
            return 0; // power-down
        return static_cast<std::uint64_t>(std::llround(kCpuHz / hz));
    }
    void present(const Row &r) override
    {
        const bool lowPower = (m_reg[0x20] & 0x08) != 0;
        const bool hr = (m_reg[0x23] & 0x08) != 0;
        const int fs = (m_reg[0x23] >> 4) & 0x03;
        // DS Table 4 (mg/digit at ±2/4/8/16 g): HR 1/2/4/12, normal 4/8/16/48, low-power
        // 16/32/64/192; output left-justified in 16 bits with 12, 10 or 8 bits.
        static const double kMgHr[4] = {1, 2, 4, 12};
        const double mg = kMgHr[fs] * (lowPower ? 16.0 : hr ? 1.0 : 4.0);
        const int bits = lowPower ? 8 : hr ? 12 : 10;
        const double half = std::ldexp(1.0, bits - 1);
        for (int i = 0; i < 3; ++i) {
            // The CSV's counts are at 1000 per g (1 mg each).
            const std::int16_t v = saturate(r.e[static_cast<std::size_t>(i)] / mg, -half, half - 1);
            shown[static_cast<std::size_t>(i)] = v;
            const auto u = static_cast<std::uint16_t>(static_cast<std::uint16_t>(v) << (16 - bits));
            m_reg[static_cast<std::size_t>(0x28 + 2 * i)] = static_cast<std::uint8_t>(u & 0xFF);
            m_reg[static_cast<std::size_t>(0x29 + 2 * i)] = static_cast<std::uint8_t>(u >> 8);
        }
        if (m_reg[0x27] & 0x08)
            m_reg[0x27] = static_cast<std::uint8_t>(m_reg[0x27] | 0xF0); // ZYXOR, ZOR, YOR, XOR
        m_reg[0x27] = static_cast<std::uint8_t>(m_reg[0x27] | 0x0F);     // ZYXDA, ZDA, YDA, XDA
    }
    void dataWasRead() override { m_reg[0x27] = 0; }

private:
    bool m_wrongId;
};

// ---------------------------------------------------------------------------------------------
// The bench: simavr, the TWI slave, the UART on a pty, the sample clock.

std::atomic<bool> g_stop{false};
extern "C" void onSignal(int)
{
    g_stop = true;
}

struct Bench
{
    avr_t *avr = nullptr;
    Sensor *sensor = nullptr;
    bool noSensor = false;
    double absentFrom = -1.0, absentTo = -1.0; // s, simulated: the part is unpowered then
    bool absent = false;

    // Inside [absentFrom, absentTo) the part is unpowered: no samples, no answer. It comes back
    // as from power-up (its registers at their reset values: the firmware must set it up again).
    void updatePresence()
    {
        const double t = simSeconds();
        const bool now = t >= absentFrom && t < absentTo;
        if (now == absent)
            return;
        absent = now;
        sensor->reset();
        sensor->streaming = false;
        sensor->outputsRead = true;
        rearm();
    }
    std::vector<Row> rows;
    double lead = 0.5;     // s: csv_t = simulated_t - lead
    double odrScale = 1.0; // the part's clock runs this many times its nominal rate
    std::size_t row = 0;
    std::FILE *presented = nullptr;
    std::uint64_t presentedCount = 0;
    double firstPresentedS = -1.0;
    double shownAtS = 0.0;    // simulated s at which the outputs got their sample
    std::size_t shownRow = 0; // the CSV row of that sample

    avr_irq_t *twiIn = nullptr;
    bool selected = false;   // addressed by the last START
    bool firstWrite = false; // the next written byte is the register pointer
    bool readDataInTransaction = false;
    bool pendingPresent = false; // a sample came during a burst read of the outputs (BDU)

    std::uint64_t period = 0; // cycles, 0: not measuring
    int master = -1;
    std::string out;                 // UART bytes not yet written to the pty
    std::FILE *transcript = nullptr; // every UART byte, for --transcript
    std::uint64_t uartBytes = 0;

    double simSeconds() const { return static_cast<double>(avr->cycle) / kCpuHz; }

    const Row &rowAt(double simT)
    {
        const double t = simT - lead;
        while (row + 1 < rows.size() && rows[row + 1].t <= t)
            ++row;
        return rows[row];
    }

    void presentNow()
    {
        const double t = simSeconds();
        sensor->beforePresent();
        sensor->present(rowAt(t));
        ++presentedCount;
        shownAtS = t;
        shownRow = row;
        if (firstPresentedS < 0.0)
            firstPresentedS = t;
    }

    // The firmware read the outputs: one line of --presented for the sample it got.
    void logRead()
    {
        if (!presented)
            return;
        std::fprintf(presented, "%.9f,%.9f,%zu,%d,%d,%d", shownAtS, simSeconds(), shownRow,
                     sensor->shown[0], sensor->shown[1], sensor->shown[2]);
        if (sensor->hasTemp)
            std::fprintf(presented, ",%d", sensor->shownTemp);
        std::fputc('\n', presented);
    }

    static avr_cycle_count_t onTick(avr_t *, avr_cycle_count_t when, void *param)
    {
        auto *b = static_cast<Bench *>(param);
        if (b->period == 0)
            return 0;
        if (b->readDataInTransaction)
            b->pendingPresent = true; // block data update: the read in progress keeps its sample
        else
            b->presentNow();
        return when + b->period;
    }

    void rearm()
    {
        sensor->periodChanged = false;
        const std::uint64_t p =
            absent ? 0
                   : static_cast<std::uint64_t>(
                         std::llround(static_cast<double>(sensor->periodCycles()) / odrScale));
        if (p == period)
            return;
        avr_cycle_timer_cancel(avr, onTick, this);
        period = p;
        if (period != 0)
            avr_cycle_timer_register(avr, period, onTick, this);
    }

    void reply(std::uint8_t msg, std::uint8_t addr, std::uint8_t data)
    {
        avr_raise_irq(twiIn, avr_twi_irq_msg(msg, addr, data));
    }

    static void onTwi(avr_irq_t *, std::uint32_t value, void *param)
    {
        auto *b = static_cast<Bench *>(param);
        avr_twi_msg_irq_t v;
        v.u.v = value;
        const std::uint8_t msg = v.u.twi.msg;
        if (msg & TWI_COND_STOP)
            b->endTransaction();
        if (msg & TWI_COND_START) {
            b->selected = false;
            b->updatePresence();
            if (!b->noSensor && !b->absent && (v.u.twi.addr >> 1) == b->sensor->address()) {
                b->selected = true;
                b->firstWrite = (v.u.twi.addr & 1) == 0;
                b->reply(TWI_COND_ACK, v.u.twi.addr, 1);
            }
        }
        if (!b->selected)
            return;
        if (msg & TWI_COND_WRITE) {
            b->reply(TWI_COND_ACK, v.u.twi.addr, 1);
            if (b->firstWrite) {
                b->sensor->setPointer(v.u.twi.data);
                b->firstWrite = false;
            } else {
                b->sensor->writeRegister(b->sensor->pointer(), v.u.twi.data);
                b->sensor->advance();
                if (b->sensor->periodChanged)
                    b->rearm();
            }
        }
        if (msg & TWI_COND_READ) {
            const std::uint8_t reg = b->sensor->pointer();
            b->noteDataRead(reg);
            const std::uint8_t data = b->sensor->readRegister(reg);
            b->sensor->advance();
            b->reply(TWI_COND_READ, v.u.twi.addr, data);
        }
    }

    void noteDataRead(std::uint8_t reg)
    {
        const std::uint8_t a = sensor->address();
        const bool output = (a == 0x68 && reg >= 0x3B && reg <= 0x42) ||
                            (a == 0x53 && reg >= 0x32 && reg <= 0x37) ||
                            (a == 0x18 && reg >= 0x28 && reg <= 0x2D);
        if (output)
            readDataInTransaction = true;
    }

    void endTransaction()
    {
        if (selected && readDataInTransaction) {
            sensor->dataWasRead();
            sensor->streaming = true;
            sensor->outputsRead = true;
            logRead();
        }
        readDataInTransaction = false;
        selected = false;
        if (pendingPresent) {
            pendingPresent = false;
            presentNow();
        }
    }

    static void onUart(avr_irq_t *, std::uint32_t value, void *param)
    {
        auto *b = static_cast<Bench *>(param);
        b->out.push_back(static_cast<char>(value & 0xFF));
        if (b->transcript)
            std::fputc(static_cast<int>(value & 0xFF), b->transcript);
        ++b->uartBytes;
        if (value == '\n' || b->out.size() >= 256)
            b->flush();
    }

    // Writes what the firmware sent to the pty, waiting for the reader as long as it takes:
    // the simulation pauses while nobody reads, so no byte is lost.
    void flush()
    {
        std::size_t done = 0;
        while (done < out.size() && !g_stop) {
            const ssize_t n = ::write(master, out.data() + done, out.size() - done);
            if (n > 0) {
                done += static_cast<std::size_t>(n);
                continue;
            }
            if (n < 0 && errno != EAGAIN && errno != EINTR) {
                std::fprintf(stderr, "avr_bench: writing the pty failed: %s\n",
                             std::strerror(errno));
                g_stop = true;
                break;
            }
            pollfd p{master, POLLOUT, 0};
            ::poll(&p, 1, 100);
        }
        out.clear();
    }
};

bool openPty(const std::string &link, int &master, std::string &why)
{
    master = ::posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || ::grantpt(master) != 0 || ::unlockpt(master) != 0) {
        why = std::string("posix_openpt: ") + std::strerror(errno);
        return false;
    }
    const char *name = ::ptsname(master);
    if (!name) {
        why = "ptsname failed";
        return false;
    }
    // Raw mode on the slave (the bytes reach the reader as the UART sent them), then close it:
    // from then on the master reports POLLHUP until a reader opens the slave (waitForReader).
    const int slave = ::open(name, O_RDWR | O_NOCTTY);
    if (slave < 0) {
        why = std::string("opening ") + name + ": " + std::strerror(errno);
        return false;
    }
    termios tio{};
    ::tcgetattr(slave, &tio);
    ::cfmakeraw(&tio);
    ::tcsetattr(slave, TCSANOW, &tio);
    ::close(slave);
    ::fcntl(master, F_SETFL, ::fcntl(master, F_GETFL) | O_NONBLOCK);
    if (!link.empty()) {
        const std::string tmp = link + ".tmp";
        ::unlink(tmp.c_str());
        if (::symlink(name, tmp.c_str()) != 0 || ::rename(tmp.c_str(), link.c_str()) != 0) {
            why = "cannot link " + link + " to " + name + ": " + std::strerror(errno);
            return false;
        }
    }
    return true;
}

// Waits until a reader has the slave open (the master stops reporting POLLHUP), and 200 ms
// more for it to finish configuring the port (a reader that flushes the port when it opens it
// would otherwise discard the first lines, the id line among them). False after `timeoutS`.
bool waitForReader(int master, double timeoutS)
{
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutS);
    while (!g_stop && std::chrono::steady_clock::now() < end) {
        pollfd p{master, POLLOUT, 0};
        ::poll(&p, 1, 0);
        if (!(p.revents & POLLHUP)) {
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            return true;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return false;
}

int usage(const char *why)
{
    std::fprintf(stderr,
                 "avr_bench: %s\nusage: avr_bench --elf FILE --part mpu6050|adxl345|lis3dh "
                 "--samples CSV --link PATH [--duration S] [--lead S] [--presented FILE] "
                 "[--no-sensor] [--wrong-id] [--hold S] [--wait S] [--transcript FILE] "
                 "[--odr-scale F] [--absent FROM:TO]\n",
                 why);
    return 2;
}

} // namespace

int main(int argc, char **argv)
{
    std::string elf, part, samples, link, presentedPath, transcriptPath;
    double duration = 5.0, lead = 0.5, hold = 0.0, waitS = 60.0, odrScale = 1.0;
    bool noSensor = false, wrongId = false;
    double absentFrom = -1.0, absentTo = -1.0;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const auto value = [&]() -> const char * { return i + 1 < argc ? argv[++i] : nullptr; };
        const char *v = nullptr;
        if (a == "--no-sensor")
            noSensor = true;
        else if (a == "--absent") {
            if (!(v = value()) || std::sscanf(v, "%lf:%lf", &absentFrom, &absentTo) != 2 ||
                !(absentFrom >= 0.0 && absentTo > absentFrom))
                return usage("--absent needs FROM:TO, simulated seconds");
        } else if (a == "--wrong-id")
            wrongId = true;
        else if (a == "--elf" || a == "--part" || a == "--samples" || a == "--link" ||
                 a == "--presented" || a == "--transcript" || a == "--duration" || a == "--lead" ||
                 a == "--hold" || a == "--wait" || a == "--odr-scale") {
            if (!(v = value()))
                return usage((a + " needs a value").c_str());
            if (a == "--elf")
                elf = v;
            else if (a == "--part")
                part = v;
            else if (a == "--samples")
                samples = v;
            else if (a == "--link")
                link = v;
            else if (a == "--presented")
                presentedPath = v;
            else if (a == "--transcript")
                transcriptPath = v;
            else {
                char *end = nullptr;
                const double d = std::strtod(v, &end);
                if (*end != '\0' || !(d >= 0.0) || d > 1e6)
                    return usage((a + ": not a number of seconds: " + v).c_str());
                if (a == "--odr-scale" && !(d >= 0.5 && d <= 2.0))
                    return usage("--odr-scale: a factor from 0.5 to 2");
                (a == "--duration"    ? duration
                 : a == "--lead"      ? lead
                 : a == "--hold"      ? hold
                 : a == "--odr-scale" ? odrScale
                                      : waitS) = d;
            }
        } else
            return usage(("unknown option " + a).c_str());
    }
    if (elf.empty() || part.empty() || samples.empty())
        return usage("--elf, --part and --samples are required");

    Bench b;
    b.lead = lead;
    b.odrScale = odrScale;
    b.noSensor = noSensor;
    b.absentFrom = absentFrom;
    b.absentTo = absentTo;
    std::string why;
    if (!readSamples(samples, b.rows, why))
        return usage(why.c_str());
    Mpu6050 mpu(wrongId);
    Adxl345 adxl(wrongId);
    Lis3dh lis(wrongId);
    if (part == "mpu6050")
        b.sensor = &mpu;
    else if (part == "adxl345")
        b.sensor = &adxl;
    else if (part == "lis3dh")
        b.sensor = &lis;
    else
        return usage(("unknown part " + part).c_str());

    elf_firmware_t fw{};
    if (elf_read_firmware(elf.c_str(), &fw) != 0)
        return usage(("cannot read " + elf).c_str());
    b.avr = avr_make_mcu_by_name("atmega328p");
    if (!b.avr)
        return usage("simavr has no atmega328p");
    avr_init(b.avr);
    b.avr->log = LOG_ERROR;
    b.avr->frequency = static_cast<std::uint32_t>(kCpuHz);
    fw.frequency = b.avr->frequency;
    avr_load_firmware(b.avr, &fw);
    // While the AVR sleeps, simavr skips to its next timer event and by default then sleeps the
    // host for the skipped time (real-time pacing); here the pty's reader paces the run instead.
    b.avr->sleep = [](avr_t *, avr_cycle_count_t) {};

    // The TWI master's messages come out of TWI_IRQ_OUTPUT; the slave answers on TWI_IRQ_INPUT.
    avr_irq_register_notify(avr_io_getirq(b.avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_OUTPUT),
                            Bench::onTwi, &b);
    b.twiIn = avr_io_getirq(b.avr, AVR_IOCTL_TWI_GETIRQ(0), TWI_IRQ_INPUT);
    // UART: no console echo and no host sleep while the firmware polls (the flags simavr sets by
    // default). The transmitter is paced by simavr itself: each UDR write raises UDRE again
    // after one byte time computed from UBRR and U2X, so the firmware sees the real baud rate.
    // XON/XOFF only pace input to the AVR, which these programs do not read.
    std::uint32_t flags = 0;
    avr_ioctl(b.avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    avr_irq_register_notify(avr_io_getirq(b.avr, AVR_IOCTL_UART_GETIRQ('0'), UART_IRQ_OUTPUT),
                            Bench::onUart, &b);

    if (!openPty(link, b.master, why)) {
        std::fprintf(stderr, "avr_bench: %s\n", why.c_str());
        return 1;
    }
    if (!presentedPath.empty()) {
        b.presented = std::fopen(presentedPath.c_str(), "w");
        if (!b.presented)
            return usage(("cannot write " + presentedPath).c_str());
        std::fprintf(b.presented, "presented_t,read_t,csv_row,ex,ey,ez%s\n",
                     b.sensor->hasTemp ? ",temp_raw" : "");
    }
    if (!transcriptPath.empty()) {
        b.transcript = std::fopen(transcriptPath.c_str(), "wb");
        if (!b.transcript)
            return usage(("cannot write " + transcriptPath).c_str());
    }
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
    std::signal(SIGPIPE, SIG_IGN);
    std::printf("avr_bench: offset: csv_t = simulated_t - %.6f s\n", lead);
    std::printf("avr_bench: %s on %s%s%s\n", elf.c_str(), link.c_str(),
                noSensor ? " (no sensor on the bus)" : "", wrongId ? " (wrong id)" : "");
    std::fflush(stdout);

    // The simulation starts when a reader has opened the port, as a real board resets when the
    // serial port is opened (DTR), so the reader sees the first line after reset.
    if (!waitForReader(b.master, waitS)) {
        std::fprintf(stderr, "avr_bench: nobody opened %s in %.0f s\n", link.c_str(), waitS);
        return 1;
    }
    const auto wall0 = std::chrono::steady_clock::now();
    const auto endCycle = static_cast<avr_cycle_count_t>(duration * kCpuHz);
    int state = cpu_Running;
    while (!g_stop && b.avr->cycle < endCycle) {
        state = avr_run(b.avr);
        if (state == cpu_Done || state == cpu_Crashed)
            break;
    }
    b.flush();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    const double sim = b.simSeconds();
    std::printf("avr_bench: simulated %.3f s in %.3f s wall: %.2f simulated s per wall s\n", sim,
                wall, wall > 0.0 ? sim / wall : 0.0);
    std::printf("avr_bench: presented %llu samples (first at simulated %.6f s), %llu overwritten "
                "unread, %llu UART bytes\n",
                static_cast<unsigned long long>(b.presentedCount), b.firstPresentedS,
                static_cast<unsigned long long>(b.sensor->overwritten),
                static_cast<unsigned long long>(b.uartBytes));
    std::printf("avr_bench: done\n");
    std::fflush(stdout);
    if (b.presented)
        std::fclose(b.presented);
    if (b.transcript)
        std::fclose(b.transcript);
    if (state == cpu_Crashed) {
        std::fprintf(stderr, "avr_bench: the AVR crashed at pc 0x%x\n",
                     static_cast<unsigned>(b.avr->pc));
        return 1;
    }
    // Keep the port open (idle) for the reader to drain it, until --hold ends or a signal.
    const auto holdEnd = std::chrono::steady_clock::now() + std::chrono::duration<double>(hold);
    while (!g_stop && std::chrono::steady_clock::now() < holdEnd)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    if (!link.empty())
        ::unlink(link.c_str());
    ::close(b.master);
    return 0;
}
