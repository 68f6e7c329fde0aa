# speed_change built against an installed wheeltrack (scripts/install-c.sh --prefix DIR):
#
#   cmake -S examples_c -B build/cmake -DCMAKE_PREFIX_PATH=DIR
#   cmake --build build/cmake
#   LD_LIBRARY_PATH=DIR/lib build/cmake/speed_change out.csv
#
# (The Makefile beside it builds the examples against the build tree instead.)
cmake_minimum_required(VERSION 3.16)
project(wheeltrack_examples C)

find_package(wheeltrack 0.1 CONFIG REQUIRED)

add_executable(speed_change speed_change.c)
set_target_properties(speed_change PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(speed_change PRIVATE -Wall -Wextra -Werror)
target_link_libraries(speed_change PRIVATE wheeltrack::wheeltrack)
