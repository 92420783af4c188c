// Unit tests of libsph (Catch2): kernels, neighbour search, equations.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>
