#include "swimbench/drivers/control_loops.hpp"

#include <poll.h>
#include <sys/prctl.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <ctime>

#include "swimbench/drivers/frame_text.hpp"

namespace swimbench::drivers {
namespace {

// Waits until the descriptor is readable or the deadline (monotonic us) passes.
void wait_until(int fd, std::uint64_t deadline_us) {
  const std::uint64_t now = monotonic_now_us();
  if (deadline_us <= now) return;
  const std::uint64_t wait = deadline_us - now;
  timespec ts{static_cast<time_t>(wait / 1000000), static_cast<long>((wait % 1000000) * 1000)};
  pollfd p{fd, POLLIN, 0};
  ::ppoll(&p, 1, &ts, nullptr);
}

}  // namespace

void CandumpWriter::write(const CanFrame& frame, std::uint64_t timestamp_us) {
  CandumpRecord r;
  r.seconds = static_cast<std::int64_t>(timestamp_us / 1000000);
  r.microseconds = static_cast<std::uint32_t>(timestamp_us % 1000000);
  r.interface = interface_;
  r.frame = frame;
  out_ << format_candump_line(r) << '\n';
}

namespace {

// Bins: one per microsecond below kExact us; above, kSteps per octave (the six bits after the
// leading one).
constexpr int kExact = 1024, kExactBits = 10, kSteps = 64, kStepBits = 6;
constexpr int kBins = kExact + (32 - kExactBits) * kSteps;

int lateness_bin(std::uint32_t v) {
  if (v < kExact) return static_cast<int>(v);
  const int e = std::bit_width(v) - 1;  // kExactBits..31
  return kExact + (e - kExactBits) * kSteps +
         static_cast<int>((v >> (e - kStepBits)) & (kSteps - 1));
}

double lateness_bin_floor(int bin) {
  if (bin < kExact) return bin;
  const int e = kExactBits + (bin - kExact) / kSteps, m = (bin - kExact) % kSteps;
  return std::ldexp(1.0 + static_cast<double>(m) / kSteps, e);
}

}  // namespace

LatenessStats::LatenessStats() : bins_(kBins, 0) {}

void LatenessStats::record(std::uint64_t late_us) {
  const auto v = static_cast<std::uint32_t>(std::min<std::uint64_t>(late_us, UINT32_MAX));
  ++bins_[static_cast<std::size_t>(lateness_bin(v))];
  ++ticks_;
  max_ = std::max(max_, v);
}

double LatenessStats::percentile(double p) const {
  if (ticks_ == 0) return 0.0;
  // The k-th smallest (from 0), as a sorted copy of every tick would give it.
  const auto k = static_cast<std::uint64_t>(std::min<double>(
      static_cast<double>(ticks_ - 1), std::floor(p / 100.0 * static_cast<double>(ticks_))));
  if (k == ticks_ - 1) return max_;  // the largest is known exactly
  std::uint64_t seen = 0;
  for (int b = 0; b < kBins; ++b) {
    seen += bins_[static_cast<std::size_t>(b)];
    if (seen > k) return std::min<double>(lateness_bin_floor(b), max_);
  }
  return max_;
}

std::string LatenessStats::summary() const {
  return std::to_string(ticks_) + " ticks, p50 " +
         std::to_string(static_cast<long>(percentile(50))) + " us, p99 " +
         std::to_string(static_cast<long>(percentile(99))) + " us, max " + std::to_string(max()) +
         " us";
}

namespace {

class LoggingSink : public FrameSink {
 public:
  LoggingSink(CanTransport& t, CandumpWriter* log) : t_(t), log_(log) {}
  bool send(const CanFrame& f) override {
    const bool ok = t_.send(f);
    if (ok && log_ != nullptr) log_->write(f, realtime_now_us());
    return ok;
  }

 private:
  CanTransport& t_;
  CandumpWriter* log_;
};

}  // namespace

// The default 50 us timer slack would show up as tick jitter at 1 kHz.
void tighten_timer_slack() {
  ::prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
}

void ActuatorLoop::run(const std::atomic<bool>& stop, std::uint64_t duration_us) {
  tighten_timer_slack();
  const std::uint64_t start = monotonic_now_us();
  LoggingSink sink(transport_, log);
  std::vector<ReceivedFrame> rx;
  while (!stop.load(std::memory_order_relaxed)) {
    std::uint64_t now = monotonic_now_us();
    if (duration_us != 0 && now - start >= duration_us) break;
    const std::uint64_t deadline = client_.next_tick_us();
    if (now < deadline) {
      wait_until(transport_.fd(), deadline);
      now = monotonic_now_us();
    }
    rx.clear();
    if (!transport_.receive(rx, 0)) break;
    for (const ReceivedFrame& r : rx) {
      if (log != nullptr) log->write(r.frame, r.timestamp_us);
      client_.on_frame(r.frame, now);
    }
    if (now >= client_.next_tick_us()) {
      const std::uint64_t scheduled = client_.next_tick_us();
      if (before_tick) before_tick(now);
      client_.tick(now, sink);
      if (record_lateness && scheduled != 0) {
        lateness_.record(now - scheduled);
      }
    }
  }
}

void NodeLoop::run(const std::atomic<bool>& stop, std::uint64_t duration_us) {
  tighten_timer_slack();
  const std::uint64_t start = monotonic_now_us();
  node_.boot(start);
  std::uint64_t next_tick = start;
  std::vector<ReceivedFrame> rx;
  while (!stop.load(std::memory_order_relaxed)) {
    std::uint64_t now = monotonic_now_us();
    if (duration_us != 0 && now - start >= duration_us) break;
    if (now < next_tick) {
      wait_until(transport_.fd(), next_tick);
      now = monotonic_now_us();
    }
    rx.clear();
    if (!transport_.receive(rx, 0)) break;
    for (const ReceivedFrame& r : rx) {
      if (log != nullptr) log->write(r.frame, r.timestamp_us);
      node_.on_frame(r.frame, now);
      if (after_frame) after_frame(r.frame, now);
    }
    if (now >= next_tick) {
      if (before_tick) before_tick(now);
      node_.tick(now);
      next_tick = now + tick_us;
    }
    CanFrame f;
    while (node_.pop_outbox(f)) {
      if (transport_.send(f) && log != nullptr) log->write(f, realtime_now_us());
    }
  }
}

}  // namespace swimbench::drivers
