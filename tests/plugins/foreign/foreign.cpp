// A shared library that has nothing to do with gopla (no gopla symbols, no
// gopla dependency), dropped into a plugin folder by mistake. Its initialiser
// leaves a mark in the environment: a directory scan must never run it.
#include <cstdlib>

extern "C" __attribute__((visibility("default"))) int foreign_answer() {
  return 42;
}

__attribute__((constructor)) static void foreign_mark_loaded() {
  setenv("GOPLA_TEST_FOREIGN_LOADED", "1", 1);
}
