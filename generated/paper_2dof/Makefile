# Builds libpaper_2dof.a from the generated sources. Honours CC, CFLAGS, AR, ARFLAGS:
#   make                                   host build with the system compiler
#   make CC=arm-none-eabi-gcc CFLAGS="-mcpu=cortex-m4 -mthumb -mfloat-abi=hard -mfpu=fpv4-sp-d16 -O2"
CC      ?= cc
AR      ?= ar
ARFLAGS ?= rcs
CFLAGS  ?= -O2
WARN    := -std=c99 -Wall -Wextra -Wpedantic -Wconversion -Wshadow
SRCS := paper_2dof_controller.c paper_2dof_model.c
OBJS := $(SRCS:.c=.o)

all: libpaper_2dof.a

libpaper_2dof.a: $(OBJS)
	$(AR) $(ARFLAGS) $@ $^

%.o: %.c
	$(CC) $(WARN) $(CFLAGS) -c $< -o $@

example: example_main.c libpaper_2dof.a
	$(CC) $(WARN) $(CFLAGS) example_main.c libpaper_2dof.a -lm -o example

clean:
	rm -f $(OBJS) libpaper_2dof.a example

.PHONY: all clean example
