// A shared library with no SoftAfford entry point.
extern "C" __attribute__((visibility("default"))) int softafford_not_the_entry_point() {
  return 7;
}
