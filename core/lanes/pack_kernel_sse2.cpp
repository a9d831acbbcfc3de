// The lane kernels compiled for one instruction set (core/CMakeLists.txt sets
// this file's target flags); pack_kernel.cpp chooses among them at run time.
#define SIXDOF_LANE_ISA isa_sse2
#include "core/lanes/pack_kernel_impl.hpp"
