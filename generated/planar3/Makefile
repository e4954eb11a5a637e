# generated from codegen/templates/c/Makefile.j2, do not edit
# Builds build/libplanar3.a, build/libplanar3.so and build/example.
# Override the compiler or flags on the command line: make CC=clang CFLAGS="-O2 -std=c99 -fPIC"
CC ?= cc
AR ?= ar
CFLAGS ?= -O3 -std=c99 -fPIC
LDLIBS ?= -lm

SOURCES := planar3.c planar3_api.c planar3_concurrent.c
OBJECTS := $(SOURCES:%.c=build/%.o)

.PHONY: all clean run-example

all: build/libplanar3.a build/libplanar3.so build/example

build:
	mkdir -p build

build/%.o: %.c planar3.h | build
	$(CC) $(CFLAGS) -c $< -o $@

build/libplanar3.a: $(OBJECTS)
	$(AR) rcs $@ $^

build/libplanar3.so: $(OBJECTS)
	$(CC) -shared -o $@ $^ $(LDLIBS)

build/example: example.c build/libplanar3.a planar3.h
	$(CC) $(CFLAGS) -o $@ example.c build/libplanar3.a $(LDLIBS)

run-example: build/example
	./build/example

clean:
	rm -rf build
