# Firmware builds of core/fc, unchanged, for the ArduPilotMega 2 (ATmega2560) and a Cortex-M4F, plus the
# host harness that counts AVR cycles under simavr. Driven by benchmarks/firmware_cycles.py; the flight images
# alone, from the committed parameter block:
#   make -C firmware
# GEN holds oc_params_generated.h (omnicopter export-gains) and, for the replay images,
# oc_recorded_flight.h (written by benchmarks/firmware_cycles.py).
ROOT := $(abspath ..)
BUILD ?= $(ROOT)/build/firmware
GEN ?= $(ROOT)/firmware/generated
FC_SRC := $(wildcard $(ROOT)/core/fc/*.c)
WARN := -Wall -Wextra -Wno-unused-function

AVR_CC := avr-gcc
AVR_FLAGS := -mmcu=atmega2560 -DF_CPU=16000000UL -Os -std=c99 $(WARN) -ffunction-sections -fdata-sections \
	-I$(ROOT)/core/fc -I$(GEN)
AVR_LD := -Wl,--gc-sections -lm

ARM_CC := arm-none-eabi-gcc
ARM_FLAGS := -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -O2 -std=c99 $(WARN) \
	-ffunction-sections -fdata-sections -fsingle-precision-constant -I$(ROOT)/core/fc -I$(GEN)
ARM_LD := -T$(ROOT)/firmware/m4f/link.ld -nostartfiles --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections -lm

.PHONY: all images bench sitl clean
# The flight images (needs only the parameter block).
all images: $(BUILD)/avr/omnicopter_apm2.elf $(BUILD)/m4f/omnicopter_m4f.elf
# The replay images, the simavr harness and the host replay (need oc_recorded_flight.h in GEN too).
bench: $(BUILD)/avr/replay_avr.elf $(BUILD)/avr/replay_avr_parts.elf $(BUILD)/m4f/replay_m4f.elf \
	$(BUILD)/host/simavr_cycles $(BUILD)/host/replay_host $(BUILD)/avr/ops_avr.elf \
	$(BUILD)/avr/background_avr.elf $(BUILD)/avr/mavlink_avr.elf

# The flight image in the loop: the APM2 image and the simavr bridge that omnicopter.sitl drives.
sitl: $(BUILD)/avr/omnicopter_apm2.elf $(BUILD)/host/libomnicopter_sitl.so

$(BUILD)/avr/omnicopter_apm2.elf: $(FC_SRC) $(wildcard apm2/*.c apm2/*.h) $(GEN)/oc_params_generated.h
	@mkdir -p $(@D)
	$(AVR_CC) $(AVR_FLAGS) -Iapm2 $(FC_SRC) apm2/*.c -o $@ $(AVR_LD)

# simavr reads the MCU and clock from a .mmcu section, which --gc-sections would drop.
$(BUILD)/avr/replay_avr.elf: $(FC_SRC) bench/replay.c bench/avr/target.h $(GEN)/oc_params_generated.h $(GEN)/oc_recorded_flight.h
	@mkdir -p $(@D)
	$(AVR_CC) $(AVR_FLAGS) -Ibench/avr -I/usr/include/simavr/avr $(FC_SRC) bench/replay.c -o $@ $(AVR_LD) \
		-Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000

# The same replay with the flight step's part markers (per-part cycles; its step totals carry the markers).
$(BUILD)/avr/replay_avr_parts.elf: $(FC_SRC) bench/replay.c bench/avr/target.h bench/avr/parts.h $(GEN)/oc_params_generated.h $(GEN)/oc_recorded_flight.h
	@mkdir -p $(@D)
	$(AVR_CC) $(AVR_FLAGS) -include bench/avr/parts.h -Ibench/avr -I/usr/include/simavr/avr $(FC_SRC) bench/replay.c -o $@ \
		$(AVR_LD) -Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000

# The APM2 main loop's background (the uplink's bytes, the telemetry packet) with the board's own uplink code.
$(BUILD)/avr/background_avr.elf: bench/avr/background.c bench/avr/target.h apm2/uplink.c apm2/uplink.h $(FC_SRC)
	@mkdir -p $(@D)
	$(AVR_CC) $(AVR_FLAGS) -Ibench/avr -Iapm2 -I/usr/include/simavr/avr bench/avr/background.c apm2/uplink.c \
		$(ROOT)/core/fc/oc_link.c $(ROOT)/core/fc/oc_supervisor.c -o $@ $(AVR_LD) \
		-Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000

# The MAVLink endpoint's pieces: each uplink byte, its tick, each message's packing (core/fc/oc_mavlink.c).
$(BUILD)/avr/mavlink_avr.elf: bench/avr/mavlink.c bench/avr/target.h $(FC_SRC) $(GEN)/oc_params_generated.h
	@mkdir -p $(@D)
	$(AVR_CC) $(AVR_FLAGS) -Ibench/avr -I/usr/include/simavr/avr bench/avr/mavlink.c $(FC_SRC) -o $@ $(AVR_LD) \
		-Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000

# One arithmetic operation at a time: soft-float against fixed-point integer forms, avr-libc's inverse
# trigonometry against the flight code's polynomials.
$(BUILD)/avr/ops_avr.elf: bench/avr/ops.c bench/avr/target.h $(ROOT)/core/fc/oc_approx.c
	@mkdir -p $(@D)
	$(AVR_CC) $(AVR_FLAGS) -Ibench/avr -I/usr/include/simavr/avr bench/avr/ops.c $(ROOT)/core/fc/oc_approx.c -o $@ \
		$(AVR_LD) \
		-Wl,--undefined=_mmcu,--section-start=.mmcu=0x910000

$(BUILD)/m4f/omnicopter_m4f.elf: $(FC_SRC) m4f/main.c m4f/startup.c m4f/link.ld $(GEN)/oc_params_generated.h
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_FLAGS) $(FC_SRC) m4f/main.c m4f/startup.c -o $@ $(ARM_LD)

$(BUILD)/m4f/replay_m4f.elf: $(FC_SRC) bench/replay.c bench/m4f/target.h m4f/startup.c m4f/link.ld $(GEN)/oc_params_generated.h $(GEN)/oc_recorded_flight.h
	@mkdir -p $(@D)
	$(ARM_CC) $(ARM_FLAGS) -Ibench/m4f $(FC_SRC) bench/replay.c m4f/startup.c -o $@ $(ARM_LD)

$(BUILD)/host/simavr_cycles: host/simavr_cycles.c
	@mkdir -p $(@D)
	cc -O2 -std=c99 -Wall $< -o $@ $$(pkg-config --cflags --libs simavr) -lelf

$(BUILD)/host/libomnicopter_sitl.so: host/sitl_bridge.c
	@mkdir -p $(@D)
	cc -O2 -std=c99 -Wall -Wextra -fPIC -shared $< -o $@ $$(pkg-config --cflags --libs simavr) -lelf

# The same replay built natively with the host's C compiler (parity with the simulator's build).
$(BUILD)/host/replay_host: $(FC_SRC) bench/replay.c bench/host/target.h $(GEN)/oc_params_generated.h $(GEN)/oc_recorded_flight.h
	@mkdir -p $(@D)
	cc -O2 -std=c99 $(WARN) -Ibench/host -I$(ROOT)/core/fc -I$(GEN) $(FC_SRC) bench/replay.c -o $@ -lm

clean:
	rm -rf $(BUILD)
