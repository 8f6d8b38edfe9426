# AccelCal firmware: one program per part for the ATmega328P (Arduino Uno/Nano) at 16 MHz,
# with Debian's gcc-avr and avr-libc (no Arduino core).
#   make                 every part at its default rate: mpu6050.hex adxl345.hex lis3dh.hex
#   make RATE=1000 mpu6050.hex   the MPU-6050 at 1 kHz (1 Mbaud); RATE=400 for the ADXL345
#   make flash PART=mpu6050 PORT=/dev/ttyUSB0 [BAUD=57600 for an old Nano bootloader]
# CMake builds the same programs (ACCELCAL_BUILD_FIRMWARE, firmware/CMakeLists.txt).
CC = avr-gcc
OBJCOPY = avr-objcopy
SIZE = avr-size
MCU = atmega328p
CFLAGS = -std=c11 -Wall -Wextra -Werror -Os -mmcu=$(MCU) -DF_CPU=16000000UL \
         -ffunction-sections -fdata-sections
LDFLAGS = -mmcu=$(MCU) -Wl,--gc-sections
ifdef RATE
CFLAGS += -DRATE=$(RATE)
endif
COMMON = common/accelcal.c common/clock.c common/fmt.c common/twi.c common/uart.c
HEADERS = $(wildcard common/*.h)
PARTS = mpu6050 adxl345 lis3dh
PORT ?= /dev/ttyUSB0
BAUD ?= 115200

all: $(PARTS:%=%.hex)

define program
$(1).elf: $(1)/$(1).c $$(COMMON) $$(HEADERS)
	$$(CC) $$(CFLAGS) $$(LDFLAGS) -o $$@ $$< $$(COMMON)
	$$(SIZE) $$@
endef
$(foreach p,$(PARTS),$(eval $(call program,$(p))))

%.hex: %.elf
	$(OBJCOPY) -O ihex -R .eeprom $< $@

flash: $(PART).hex
	avrdude -p m328p -c arduino -P $(PORT) -b $(BAUD) -U flash:w:$(PART).hex

clean:
	rm -f $(PARTS:%=%.elf) $(PARTS:%=%.hex)

.PHONY: all flash clean
