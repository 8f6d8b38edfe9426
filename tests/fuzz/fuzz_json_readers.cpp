// libFuzzer target for the JSON readers (adapters/formats): the first byte picks the reader
// (session, coefficients, MLP, noise model); the rest is the file, parsed as readObjectFile does.
// Invariants: no crash, no leak (ASan), no undefined behaviour (UBSan: e.g. a version of 1e10
// converted to int); bad input is refused only with an InputError whose message names the file.
#include "adapters/formats/coefficients_json.h"
#include "adapters/formats/json_util.h"
#include "adapters/formats/mlp_json.h"
#include "adapters/formats/noise_json.h"
#include "adapters/formats/session_json.h"

#include <cstdint>
#include <cstdlib>
#include <string>

using namespace accelcal;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    const QByteArray bytes(reinterpret_cast<const char *>(data + 1),
                           static_cast<qsizetype>(size - 1));
    const std::string name = "fuzz.json";
    try {
        const QJsonObject o = json::parseObject(bytes, name);
        switch (data[0] % 4) {
        case 0:
            sessionFromJson(o, name);
            break;
        case 1:
            coefficientsFromJson(o, name);
            break;
        case 2:
            mlpFromJson(o, name);
            break;
        default:
            noiseModelFromJson(o, name);
            break;
        }
    } catch (const InputError &e) {
        if (std::string(e.what()).rfind(name, 0) != 0)
            std::abort();
    }
    return 0;
}
