// Defines no entry point of its own; dlsym finds the one of its dependency (provider), which
// the loader must reject (the symbol does not come from this file).
extern "C" __attribute__((visibility("default"))) int softafford_borrowed_marker() {
  return 1;
}
