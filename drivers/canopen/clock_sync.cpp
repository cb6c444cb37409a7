#include "drivers/canopen/clock_sync.hpp"

#include <cmath>

namespace motion::drivers::canopen {

void ClockSyncEstimator::reset() noexcept { *this = ClockSyncEstimator{}; }

void ClockSyncEstimator::add(rt::Nanos master_ns, std::uint32_t node_us) noexcept {
  if (count_ == 0 && !fitted_) {
    origin_master_ = master_ns;
    node_ns_unwrapped_ = static_cast<std::int64_t>(node_us) * 1000;
    origin_node_ns_ = node_ns_unwrapped_;
  } else {
    // Unsigned difference handles the 32-bit µs wrap (every 71.6 min).
    node_ns_unwrapped_ += static_cast<std::int64_t>(static_cast<std::uint32_t>(node_us - last_node_us_)) * 1000;
  }
  last_node_us_ = node_us;
  const double x = rt::to_seconds(master_ns - origin_master_);
  const double y = static_cast<double>((node_ns_unwrapped_ - origin_node_ns_) - (master_ns - origin_master_));
  if (fitted_) error_ns_ = std::abs(y - predict(x));
  x_[head_] = x;
  y_[head_] = y;
  head_ = (head_ + 1) % kWindow;
  if (count_ < kWindow) ++count_;
  fit();
  offset_at_last_ = predict(x) + static_cast<double>(origin_node_ns_ - origin_master_);
}

void ClockSyncEstimator::fit() noexcept {
  if (count_ < 2) {
    intercept_ = count_ == 1 ? y_[0] : 0.0;
    slope_ = 0.0;
    return;
  }
  // Centred sums: well conditioned however long the node has been up.
  double mx = 0.0, my = 0.0;
  for (std::size_t i = 0; i < count_; ++i) {
    mx += x_[i];
    my += y_[i];
  }
  mx /= static_cast<double>(count_);
  my /= static_cast<double>(count_);
  double sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < count_; ++i) {
    sxx += (x_[i] - mx) * (x_[i] - mx);
    sxy += (x_[i] - mx) * (y_[i] - my);
  }
  if (sxx <= 0.0) return;
  slope_ = sxy / sxx;
  intercept_ = my - slope_ * mx;
  drift_ = slope_ * 1e-9;  // ns per s → dimensionless
  fitted_ = count_ >= 8;
}

rt::Nanos ClockSyncEstimator::to_master(std::uint32_t node_us) const noexcept {
  // node − master = intercept + slope·x and node = master + that: solve for master.
  const std::int64_t node_ns =
      node_ns_unwrapped_ + static_cast<std::int64_t>(static_cast<std::int32_t>(node_us - last_node_us_)) * 1000;
  const double n = static_cast<double>(node_ns - origin_node_ns_);
  const double x_s = (n - intercept_) / (1e9 + slope_);
  return origin_master_ + rt::from_seconds(x_s);
}

}  // namespace motion::drivers::canopen
