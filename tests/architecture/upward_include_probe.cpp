// A file on the pddl floor (it is built with nesyplan_pddl's include directories only) that
// includes a floor above it. It must not compile: tests/architecture/expect_probes.cmake checks
// that the build refuses it because pipeline/pipeline.h is not there to be found.
#include "pddl/ast.h"
#include "pipeline/pipeline.h"

int upward_include_probe() {
  return 0;
}
