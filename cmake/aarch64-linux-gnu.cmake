# CMake toolchain: the suite cross-compiled for aarch64 on Debian (Debian's cross g++ and :arm64 multiarch libraries), its tests run under qemu-user.
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

# Libraries, headers and CMake packages from the cross sysroot and the multiarch directories
# (/usr/lib/aarch64-linux-gnu; the header-only packages in /usr/share are arch-independent),
# programs from the host; the host's x86-64 libraries never (likwid, say, is amd64 only).
set(CMAKE_FIND_ROOT_PATH /usr/aarch64-linux-gnu)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
set(CMAKE_IGNORE_PATH /usr/lib/x86_64-linux-gnu /lib/x86_64-linux-gnu)
# pkg-config (Highway) reads the aarch64 .pc files only.
set(ENV{PKG_CONFIG_LIBDIR} /usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig)
set(ENV{PKG_CONFIG_SYSROOT_DIR} "")

# ctest and gtest_discover_tests run the aarch64 binaries through qemu-user; the CPU it
# emulates comes from QEMU_CPU (tests/arm64_qemu.sh sets it per run; qemu's default is
# max). No -L /usr/aarch64-linux-gnu: the loader and every library come from the :arm64
# multiarch packages (libc6:arm64, libgomp1:arm64, ...), whereas -L would pair the cross
# package's loader with the multiarch libc, two builds of glibc.
set(CMAKE_CROSSCOMPILING_EMULATOR qemu-aarch64)
