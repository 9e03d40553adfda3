#pragma once
// VPF_DEMAND(condition, why): a check of the program's own invariants that stays on in
// release builds (unlike assert). When it fails, the program cannot go on correctly: it
// prints the condition, the file and the line, and why it matters, then aborts (a core
// dump for the bug report). Bad input is never checked with it: that is an InputError.
//
//   VPF_DEMAND(model.joints.size() == kRobotDof, "the IK is written for six joints");

#include <cstdio>
#include <cstdlib>

#define VPF_DEMAND(condition, why)                                                                                \
  do {                                                                                                            \
    if (!(condition)) {                                                                                           \
      std::fprintf(stderr, "vpf: internal error: %s failed at %s:%d: %s\n", #condition, __FILE__, __LINE__, why); \
      std::abort();                                                                                               \
    }                                                                                                             \
  } while (false)
