#include "welch_test.hpp"

#include <cmath>
#include <stdexcept>

#include "student_t.hpp"

namespace softafford::core {
namespace {

struct SampleMoments {
  double mean = 0.0, variance = 0.0;
};

SampleMoments moments(const std::vector<double>& x, const char* which) {
  if (x.size() < 2)
    throw std::invalid_argument(std::string("Welch's t-test: group ") + which + " has " +
                                std::to_string(x.size()) + " value(s), expected at least 2");
  SampleMoments m;
  for (double v : x) {
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string("Welch's t-test: group ") + which +
                                  " holds a value that is not finite");
    m.mean += v;
  }
  m.mean /= static_cast<double>(x.size());
  for (double v : x) m.variance += (v - m.mean) * (v - m.mean);
  m.variance /= static_cast<double>(x.size() - 1);
  return m;
}

}  // namespace

WelchResult welchTest(const std::vector<double>& a, const std::vector<double>& b) {
  const SampleMoments ma = moments(a, "A"), mb = moments(b, "B");
  WelchResult r;
  r.n_a = static_cast<int>(a.size());
  r.n_b = static_cast<int>(b.size());
  r.mean_a = ma.mean;
  r.mean_b = mb.mean;
  r.sd_a = std::sqrt(ma.variance);
  r.sd_b = std::sqrt(mb.variance);
  const double va = ma.variance / r.n_a, vb = mb.variance / r.n_b;
  if (va + vb == 0.0) {
    r.note = "both groups have zero variance: the test is undefined";
    return r;
  }
  r.t = (ma.mean - mb.mean) / std::sqrt(va + vb);
  r.degrees_of_freedom = (va + vb) * (va + vb) / (va * va / (r.n_a - 1) + vb * vb / (r.n_b - 1));
  r.p = studentTTwoSidedP(*r.t, *r.degrees_of_freedom);
  return r;
}

}  // namespace softafford::core
