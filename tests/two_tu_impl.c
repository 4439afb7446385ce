/* two_tu_impl.c - the translation unit that holds the implementation, for
   the compile check that links ambshadow.h from two translation units. */
#define AMBSHADOW_IMPLEMENTATION
#include "../ambshadow.h"
