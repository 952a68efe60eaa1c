// The course's emc framework, picopilot edition: emc::Rate, a loop at a fixed frequency.
// Installed as <emc/rate.h>; C++11.
#ifndef EMC_RATE_H_
#define EMC_RATE_H_

#include "emc/api.h"

namespace emc {

class EMC_FRAMEWORK_API Rate {
 public:
  // frequency in Hz; <= 0 (or not a number) means sleep() does not wait.
  Rate(double frequency);
  // Sleeps until the next period boundary (absolute times on CLOCK_MONOTONIC, so the loop does not
  // drift). A loop more than a whole period late starts a new schedule instead of catching up.
  // Returns early after Ctrl-C so the program sees IO::ok() turn false at once.
  void sleep();

 private:
  long long period_ns_;
  long long next_ns_;
};

}  // namespace emc

#endif  // EMC_RATE_H_
