#include "drivers/canopen/clock_sync.hpp"

#include <cmath>

namespace motion::drivers::canopen {

void ClockSyncEstimator::reset() noexcept { *this = ClockSyncEstimator{}; }

std::int64_t ClockSyncEstimator::unwrap(std::uint32_t node_us) const noexcept {
  if (count_ == 0 && !fitted_) return static_cast<std::int64_t>(node_us) * 1000;
  // Signed difference of the 32-bit µs counter: handles its wrap (every 71.6 min) and a stamp a
  // little older than the last one.
  return node_ns_unwrapped_ + static_cast<std::int64_t>(static_cast<std::int32_t>(node_us - last_node_us_)) * 1000;
}

void ClockSyncEstimator::add(rt::Nanos master_ns, std::uint32_t node_us) noexcept {
  const std::int64_t node_ns = unwrap(node_us);
  last_node_us_ = node_us;
  push(master_ns, node_ns);
}

void ClockSyncEstimator::push(rt::Nanos master_ns, std::int64_t node_ns) noexcept {
  if (count_ == 0 && !fitted_) {
    origin_master_ = master_ns;
    origin_node_ns_ = node_ns;
  }
  node_ns_unwrapped_ = node_ns;
  const double x = rt::to_seconds(master_ns - origin_master_);
  const double y = static_cast<double>((node_ns - origin_node_ns_) - (master_ns - origin_master_));
  if (fitted_) error_ns_ = std::abs(y - predict(x));
  x_[head_] = x;
  y_[head_] = y;
  head_ = (head_ + 1) % kWindow;
  if (count_ < kWindow) ++count_;
  fit();
  offset_at_last_ = predict(x) + static_cast<double>(origin_node_ns_ - origin_master_);
}

void ClockSyncEstimator::add_matched(const rt::Nanos* syncs, std::size_t count, std::uint32_t node_us) noexcept {
  if (count == 0) return;
  const rt::Nanos newest = syncs[count - 1];
  // A quarter of the SYNC spacing: half-way to the neighbour would be the limit of telling them apart.
  const rt::Nanos spacing = count >= 2 ? newest - syncs[count - 2] : 0;
  const double tolerance = static_cast<double>(spacing) / 4.0;
  const std::int64_t node_ns = unwrap(node_us);
  if (count_ == 0 && !fitted_) {
    // Bootstrap: the newest SYNC, once two stamps in a row agree on the offset to it.
    const double y = static_cast<double>(node_ns - newest);
    const bool agrees = have_candidate_ && (spacing == 0 || std::abs(y - last_candidate_y_) < tolerance);
    last_candidate_y_ = y;
    have_candidate_ = true;
    if (!agrees) return;
    last_node_us_ = node_us;
    push(newest, node_ns);
    return;
  }
  std::size_t best = count - 1;
  double best_residual = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    const double x = rt::to_seconds(syncs[i] - origin_master_);
    const double y = static_cast<double>((node_ns - origin_node_ns_) - (syncs[i] - origin_master_));
    const double r = std::abs(y - predict(x));
    if (i == 0 || r < best_residual) {
      best = i;
      best_residual = r;
    }
  }
  if (spacing > 0 && best_residual >= tolerance) {
    error_ns_ = best_residual;
    if (++rejects_in_row_ >= kMaxRejects) reset();
    return;
  }
  rejects_in_row_ = 0;
  last_node_us_ = node_us;
  push(syncs[best], node_ns);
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
