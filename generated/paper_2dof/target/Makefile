# The target test program: the generated model and controller on Cortex-M4F (QEMU mps2-an386).
#   make            build target_test.elf with arm-none-eabi-gcc (Debian: gcc-arm-none-eabi libnewlib-arm-none-eabi)
#   make run        run it under qemu-system-arm (Debian: qemu-system-arm); prints the outputs
#   make pil.elf    the processor-in-the-loop program (mrmgen simulate --controller target)
CC      := arm-none-eabi-gcc   # make CC=... on the command line still wins
ARCH    := -mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16
CFLAGS  ?= -O2
WARN    := -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror   # the library's strict flags, warnings as errors
SRCS := ../paper_2dof_controller.c ../paper_2dof_model.c target_test.c startup.c
PIL_SRCS := ../paper_2dof_controller.c ../paper_2dof_model.c pil.c startup.c
RUN := qemu-system-arm -M mps2-an386 -nographic -monitor none -serial none -semihosting-config enable=on,target=native -icount shift=0 -kernel

all: target_test.elf

target_test.elf: $(SRCS) target_inputs.h platform.h link.ld
	$(CC) $(ARCH) $(WARN) $(CFLAGS) -I.. -ffunction-sections -fdata-sections \
	  --specs=rdimon.specs -nostartfiles -T link.ld -Wl,--gc-sections $(SRCS) -lm -o $@

pil.elf: $(PIL_SRCS) platform.h link.ld
	$(CC) $(ARCH) $(WARN) $(CFLAGS) -I.. -ffunction-sections -fdata-sections \
	  --specs=rdimon.specs -nostartfiles -T link.ld -Wl,--gc-sections $(PIL_SRCS) -lm -o $@

run: target_test.elf
	$(RUN) ./target_test.elf

clean:
	rm -f target_test.elf pil.elf

.PHONY: all run clean
