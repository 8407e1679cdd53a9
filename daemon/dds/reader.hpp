// The one DDS read loop of radreg: a reader listener that takes every sample and hands the valid
// ones to a callable, and counts what DDS says it lost (sample-lost: a gap the reader saw in a
// writer's sequence, e.g. a keep-last history overwritten before it was taken; sample-rejected: a
// sample refused by the reader's resource limits). radregd, radreg-record, radreg-mon,
// radreg-bench and the test probe all read through it.
//
//   auto l = dds::make_listener<msg::RadarPlot>([&](const msg::RadarPlot& m) { ... });
//   node.reader(topic, Stream::kSamples, l.get());
//   l->lost(); l->rejected();
#pragma once

#include <fastdds/dds/core/status/BaseStatus.hpp>
#include <fastdds/dds/core/status/SampleRejectedStatus.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastrtps/types/TypesBase.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <memory>
#include <utility>

namespace radreg::dds {

namespace fdds = eprosima::fastdds::dds;

/// Takes every sample of a reader and calls fn(msg) for each valid one (on the listener thread).
template <class Msg, class Fn>
class SampleListener : public fdds::DataReaderListener {
 public:
  explicit SampleListener(Fn fn) : fn_(std::move(fn)) {}

  void on_data_available(fdds::DataReader* r) override {
    fdds::SampleInfo info;
    while (r->take_next_sample(&msg_, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
      if (info.valid_data) fn_(msg_);
  }
  void on_sample_lost(fdds::DataReader*, const fdds::SampleLostStatus& s) override {
    lost_.fetch_add(static_cast<std::uint64_t>(std::max(0, s.total_count_change)), std::memory_order_relaxed);
  }
  void on_sample_rejected(fdds::DataReader*, const fdds::SampleRejectedStatus& s) override {
    rejected_.fetch_add(static_cast<std::uint64_t>(s.total_count_change), std::memory_order_relaxed);
  }

  /// Samples DDS reports lost on the way (writer sequence gaps) since the start.
  std::uint64_t lost() const { return lost_.load(std::memory_order_relaxed); }
  /// Samples the reader refused (resource limits) since the start.
  std::uint64_t rejected() const { return rejected_.load(std::memory_order_relaxed); }

 private:
  Fn fn_;
  Msg msg_;  // reused: no allocation per sample for fixed-size types
  std::atomic<std::uint64_t> lost_{0}, rejected_{0};
};

template <class Msg, class Fn>
std::unique_ptr<SampleListener<Msg, Fn>> make_listener(Fn fn) {
  return std::make_unique<SampleListener<Msg, Fn>>(std::move(fn));
}

/// The status mask a SampleListener needs (data, losses, rejections).
inline fdds::StatusMask listener_mask() {
  return fdds::StatusMask::data_available() << fdds::StatusMask::sample_lost() << fdds::StatusMask::sample_rejected();
}

}  // namespace radreg::dds
