// The installed headers compile as C++11 (course programs use flags as old as -std=c++11): this
// file is built with CXX_STANDARD 11, pedantic warnings as errors.
#include <emc/data.h>
#include <emc/io.h>
#include <emc/odom.h>
#include <emc/rate.h>

#if __cplusplus != 201103L
#error "expected to be compiled as C++11"
#endif

// The structs stay aggregates, as course code initialises them with braces.
static emc::OdometryData g_odom = {0.0, 0.0, 0.0, 0.0};
static emc::ControlEffort g_effort = {0.0, 0.0, 0.0, 0.0};

double emc_cxx11_headers_touch() { return g_odom.x + g_effort.x; }
