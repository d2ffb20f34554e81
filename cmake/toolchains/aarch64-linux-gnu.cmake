# Cross-compiling rotkit for aarch64 Linux on an x86-64 Debian 12 machine, with Debian's cross
# toolchain (g++-aarch64-linux-gnu) and the arm64 libraries installed through multiarch
# (scripts/install-cross-deps.sh). Tests run under qemu-user (CMAKE_CROSSCOMPILING_EMULATOR).
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
# Multiarch: the arm64 packages' headers are in /usr/include (shared with amd64), their
# libraries and CMake packages under /usr/lib/aarch64-linux-gnu.
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)
# No -L: with the cross package's sysroot, its loader meets the multiarch libc and thread
# creation hangs under qemu; the multiarch loader and libraries are found on their own.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64-static)
