#include "softafford/serial_linear_algebra.hpp"

#include <omp.h>

namespace softafford {

SerialLinearAlgebra::SerialLinearAlgebra() : active_(!omp_in_parallel()) {
  if (!active_) return;
  saved_threads_ = omp_get_max_threads();
  saved_levels_ = omp_get_max_active_levels();
  omp_set_num_threads(1);
  omp_set_max_active_levels(0);
}

SerialLinearAlgebra::~SerialLinearAlgebra() {
  if (!active_) return;
  omp_set_max_active_levels(saved_levels_);
  omp_set_num_threads(saved_threads_);
}

}  // namespace softafford
