#pragma once
// The fuzz targets' invariant check: a broken invariant names its line and expression, then
// aborts, which libFuzzer reports with the input that broke it.
#include <cstdio>
#include <cstdlib>

#define check(ok)                                                                  \
  do {                                                                             \
    if (!(ok)) {                                                                   \
      std::fprintf(stderr, "invariant broken at line %d: %s\n", __LINE__, #ok);    \
      std::abort();                                                                \
    }                                                                              \
  } while (false)
