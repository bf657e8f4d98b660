"""The targets the generated controller is built for and proven on, as data.

A target is one `Target` below plus the templates of its family (templates/target/<family>/:
startup code, linker script, the platform header of the target test program, its Makefile). The
code that builds, runs and counts reads these fields and never branches on a target's name;
docs/targets.md says how to add one. Every flag, board and clock here was measured with Debian's
packages and QEMU (docs/targets.md).
"""

from __future__ import annotations

from dataclasses import dataclass

SECTIONS = ("-ffunction-sections", "-fdata-sections")  # lets the linker drop unused functions
STACK_BYTES = 64 * 1024  # the test program's stack, unless a target sets its own

# QEMU system emulation with semihosting for output; -icount shift=0: one instruction per virtual ns
_QEMU_SYSTEM = (
    "-nographic",
    "-monitor",
    "none",
    "-serial",
    "none",
    "-semihosting-config",
    "enable=on,target=native",
    "-icount",
    "shift=0",
)


@dataclass(frozen=True)
class Target:
    """One target: compiler, flags, board, clock, memory, and what its test program counts."""

    name: str
    cpu: str  # what `mrmgen targets` says
    fpu: str  # "none", "single", "double": the widest type the hardware computes
    family: str  # templates/target/<family>/
    cc: str
    ar: str
    size: str  # binutils' size of the toolchain
    arch: tuple[str, ...]  # code generation flags, for every object of the target
    libc: tuple[str, ...]  # what every compile needs to find the C library's headers
    link: tuple[str, ...]  # the target test program's link flags (C library, startup, memory)
    board: str  # what `mrmgen targets` says
    run: tuple[str, ...]  # the emulator command; the program comes last
    output: str  # the stream the emulator copies the program's stdout to: "stdout" or "stderr"
    clock_hz: float  # the default clock of the timing check (--clock-hz)
    unit: str  # what the test program's counter counts per step: "instructions" or "ns"
    unit_per_tick: float  # `unit`s per counter tick
    counter: str  # how it counts, for `mrmgen targets`
    packages: str  # the Debian packages of cc and the C library
    emulator_package: str  # the Debian package of run[0]
    cmake_system: str  # CMAKE_SYSTEM_NAME / CMAKE_SYSTEM_PROCESSOR of its toolchain file
    cmake_processor: str
    memory: tuple[int, int] = (0, 0)  # the linker script's RAM: origin, length (bytes)
    stack_bytes: int = STACK_BYTES  # the test program's stack

    @property
    def cflags(self) -> tuple[str, ...]:
        """What `mrmgen build --target` and the footprint compile every object with."""
        return (*self.arch, *self.libc, "-O2", *SECTIONS)

    @property
    def counts_cycles(self) -> bool:
        """Whether a step's count bounds its cycles from below (each instruction takes one at least)."""
        return self.unit == "instructions"


def _cortex_m(name, cpu, fpu, arch, machine, systick_hz, clock_hz, origin=0, note="") -> Target:
    return Target(
        name=name,
        cpu=cpu,
        fpu=fpu,
        family="cortex-m",
        cc="arm-none-eabi-gcc",
        ar="arm-none-eabi-ar",
        size="arm-none-eabi-size",
        arch=(arch[0], "-mthumb", *arch[1:]),
        libc=(),
        link=("--specs=rdimon.specs", "-nostartfiles", "-T", "link.ld", "-Wl,--gc-sections"),
        board=f"QEMU {machine}",
        run=("qemu-system-arm", "-M", machine, *_QEMU_SYSTEM, "-kernel"),
        output="stdout",
        clock_hz=clock_hz,
        unit="instructions",
        # SysTick counts the board's system clock; under -icount shift=0 one instruction is 1 ns
        unit_per_tick=1e9 / systick_hz,
        counter=f"instructions (SysTick at {systick_hz / 1e6:g} MHz under QEMU -icount shift=0){note}",
        packages="gcc-arm-none-eabi libnewlib-arm-none-eabi",
        emulator_package="qemu-system-arm",
        cmake_system="Generic",
        cmake_processor="arm",
        memory=(origin, 4 * 1024 * 1024),
    )


def _riscv(name, isa, abi, fpu, clock_hz) -> Target:
    ram = 0x80000000  # QEMU virt's DRAM; the program's flash and RAM regions both live there
    return Target(
        name=name,
        cpu=f"RISC-V {isa}",
        fpu=fpu,
        family="riscv",
        cc="riscv64-unknown-elf-gcc",
        ar="riscv64-unknown-elf-ar",
        size="riscv64-unknown-elf-size",
        arch=(f"-march={isa}", f"-mabi={abi}"),
        libc=("--specs=picolibc.specs",),
        link=(
            "--oslib=semihost",
            "--crt0=semihost",
            f"-Wl,--defsym=__flash={ram:#x}",
            "-Wl,--defsym=__flash_size=0x200000",
            f"-Wl,--defsym=__ram={ram + 0x200000:#x}",
            "-Wl,--defsym=__ram_size=0x200000",
            f"-Wl,--defsym=__stack_size={STACK_BYTES:#x}",  # stack_bytes, which picolibc.ld reads here
            "-Wl,--gc-sections",
        ),
        board="QEMU riscv32 virt, picolibc",
        run=("qemu-system-riscv32", "-M", "virt", "-bios", "none", *_QEMU_SYSTEM, "-kernel"),
        output="stderr",  # picolibc's semihosting stdout arrives on QEMU's stderr
        clock_hz=clock_hz,
        unit="instructions",
        unit_per_tick=1.0,  # mcycle follows the instruction count under -icount
        counter="instructions (mcycle under QEMU -icount shift=0)",
        packages="gcc-riscv64-unknown-elf picolibc-riscv64-unknown-elf",
        emulator_package="qemu-system-misc",
        cmake_system="Generic",
        cmake_processor="riscv32",
        memory=(ram, 4 * 1024 * 1024),
    )


TARGETS: dict[str, Target] = {
    t.name: t
    for t in (
        # clocks: a typical part of each kind (STM32F4 168 MHz, STM32F7 216 MHz, STM32L5 110 MHz,
        # STM32F1 72 MHz, GD32VF103 108 MHz, CH32V307 144 MHz, Raspberry Pi 3 1.2 GHz)
        _cortex_m(
            "cortex-m4",
            "Cortex-M4F",
            "single",
            ("-mcpu=cortex-m4", "-mfloat-abi=hard", "-mfpu=fpv4-sp-d16"),
            "mps2-an386",
            25e6,
            168e6,
        ),
        _cortex_m(
            "cortex-m7",
            "Cortex-M7",
            "double",
            ("-mcpu=cortex-m7", "-mfloat-abi=hard", "-mfpu=fpv5-d16"),
            "mps2-an500",
            25e6,
            216e6,
        ),
        _cortex_m(
            "cortex-m33",
            "Cortex-M33 (TrustZone, secure state)",
            "single",
            ("-mcpu=cortex-m33", "-mfloat-abi=hard", "-mfpu=fpv5-sp-d16"),
            "mps2-an505",
            20e6,
            110e6,
            origin=0x10000000,  # SSRAM1's secure alias, where the an505 boots
        ),
        _cortex_m(
            "cortex-m3",
            "Cortex-M3",
            "none",
            ("-mcpu=cortex-m3", "-mfloat-abi=soft"),
            "mps2-an385",
            25e6,
            72e6,
            note="; float and double in software",
        ),
        _riscv("rv32imac", "rv32imac", "ilp32", "none", 108e6),
        _riscv("rv32imafc", "rv32imafc", "ilp32f", "single", 144e6),
        Target(
            name="aarch64-linux",
            cpu="Cortex-A53 (AArch64, Linux)",
            fpu="double",
            family="linux",
            cc="aarch64-linux-gnu-gcc",
            ar="aarch64-linux-gnu-ar",
            size="aarch64-linux-gnu-size",
            arch=("-mcpu=cortex-a53",),
            libc=(),
            link=("-static",),
            board="qemu-user (qemu-aarch64-static)",
            run=("qemu-aarch64-static", "-cpu", "cortex-a53"),
            output="stdout",
            clock_hz=1.2e9,
            unit="ns",
            unit_per_tick=1.0,
            counter="ns of emulated wall time (clock_gettime; qemu-user has no -icount)",
            packages="gcc-aarch64-linux-gnu libc6-dev-arm64-cross",
            emulator_package="qemu-user-static",
            cmake_system="Linux",
            cmake_processor="aarch64",
        ),
    )
}
DEFAULT_TARGET = "cortex-m4"


def target(name: str | Target) -> Target:
    """The target called `name` (or `name` itself, a description not in TARGETS); a KeyError
    names the choices."""
    if isinstance(name, Target):
        return name
    try:
        return TARGETS[name]
    except KeyError:
        raise KeyError(f"unknown target {name!r} (choose {', '.join(TARGETS)})") from None


def tool_packages() -> dict[str, str]:
    """Each target tool and the Debian packages that provide it."""
    tools: dict[str, str] = {}
    for t in TARGETS.values():
        binutils = f"binutils-{t.cc.removesuffix('-gcc')}"
        tools.update({t.cc: t.packages, t.ar: binutils, t.size: binutils, t.run[0]: t.emulator_package})
    return tools
