// A file on the world floor that includes the floor below it: this one must compile, so that
// expect_probes.cmake's failure of the upward probe means the include, not a broken probe.
#include "pddl/ast.h"
#include "world/world.h"

int downward_include_probe() {
  return 0;
}
