# A C project that finds inoise through pkg-config (crates/inoise-c/install.sh writes
# inoise.pc) and links it: what crates/inoise-c/ci.sh configures, builds and runs.
#
#   PKG_CONFIG_PATH=PREFIX/lib/pkgconfig cmake -S crates/inoise-c/cmake -B build && cmake --build build
cmake_minimum_required(VERSION 3.13)
project(inoise_consumer C)

find_package(PkgConfig REQUIRED)
pkg_check_modules(INOISE REQUIRED IMPORTED_TARGET inoise)

add_executable(inoise_consumer main.c)
set_property(TARGET inoise_consumer PROPERTY C_STANDARD 99)
target_link_libraries(inoise_consumer PRIVATE PkgConfig::INOISE)
