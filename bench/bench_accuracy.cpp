// What accuracy costs in time: gaussian_blur's knobs, each trading error for
// taps or resolution. tools/bench_table.py joins these costs with the errors
// the GPU tests measure (tests/gpu/blur_downsample_test.cpp, blur_test.cpp)
// and the kernel truncation it computes from the tap formula.
#include "bench_cases.hpp"

namespace postfx::bench {

std::vector<Case> accuracyCases() {
  std::vector<Case> cases;
  for (double sigma : {2.0, 8.0})
    for (const char* sampling : {"discrete", "linear"})
      for (const char* quality : {"3sigma", "4sigma"})
        for (const char* downsample : {"1", "2", "4", "8"}) {
          Step step{"gaussian_blur",
                    {{"sigma", sigma},
                     {"sampling", std::string(sampling)},
                     {"quality", std::string(quality)},
                     {"downsample", std::string(downsample)}}};
          Case c;
          c.name = caseName("accuracy", step);
          c.steps = {std::move(step)};
          cases.push_back(std::move(c));
        }
  return cases;
}

}  // namespace postfx::bench
