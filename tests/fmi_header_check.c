/* Compiled by tests/test_fmi_header.py with -Werror -fsyntax-only: the official header
   declares every fmi2 function through its *TYPE typedef, so a generated declaration that
   differs in any parameter or return type is a "conflicting types" error. FMU_HEADER is the
   generated header, passed with -DFMU_HEADER='"<id>.h"'. */
#include "fmi2Functions.h"
#include FMU_HEADER
