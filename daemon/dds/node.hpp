// A Fast DDS participant with radreg's topics and QoS, shared by radregd and the DDS tools.
// The only DDS code of radreg lives in daemon/ (this folder and the daemon itself).
#pragma once

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <chrono>
#include <stdexcept>
#include <string>

namespace radreg::dds {

namespace fdds = eprosima::fastdds::dds;

inline constexpr const char* kTopicRadarPlot = "radreg/RadarPlot";
inline constexpr const char* kTopicAdsbReport = "radreg/AdsbReport";
inline constexpr const char* kTopicFilteredTrack = "radreg/FilteredTrack";
inline constexpr const char* kTopicBiasEstimate = "radreg/BiasEstimate";
inline constexpr const char* kTopicDaemonStatus = "radreg/DaemonStatus";

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NodeOptions {
  int domain_id = 0;
  std::string profiles_file;        ///< Fast DDS XML profiles; empty: the built-in defaults
  std::string participant_profile;  ///< profile name in that file; empty: its is_default_profile
  std::string name = "radreg";
};

/// QoS kinds radreg uses.
enum class Stream {
  kSamples,  ///< input sample streams (plots, ADS-B): reliable, volatile, keep-last deep
  /// the FilteredTrack output: best-effort, volatile, keep-last per track. A repaired (resent)
  /// track update would arrive after the next one, and a reliable writer's per-sample
  /// bookkeeping was what limited radregd (radreg-bench: 10k -> 20k plots/s without loss, hot
  /// path p50 61 -> 40 us). Reliable readers cannot match it; best-effort readers match either.
  kTracks,
  kState,    ///< latest value per key (bias, status): reliable, transient-local, keep-last 1
};

/// The profile_name of the participant profile marked is_default_profile="true" in a Fast DDS
/// XML file; empty if none. Throws DdsError when the file cannot be read.
std::string default_participant_profile(const std::string& profiles_file);
/// Whether Fast DDS can load `profiles_file` and finds the participant profile (the named one, or
/// the file's default): "" when it can, else what is wrong.
std::string check_profiles(const std::string& profiles_file, const std::string& participant_profile);

class Node {
 public:
  explicit Node(const NodeOptions& opt);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  /// Registers the type (once) and creates (or returns) the topic.
  fdds::Topic* topic(const std::string& name, fdds::TypeSupport type);
  fdds::DataWriter* writer(fdds::Topic* t, Stream s, int depth = 2000);
  fdds::DataReader* reader(fdds::Topic* t, Stream s, fdds::DataReaderListener* l, int depth = 2000);

  fdds::DomainParticipant* participant() { return participant_; }

  /// Waits until the writer has matched at least n readers (or the timeout passes).
  static bool wait_matched(fdds::DataWriter* w, int n, std::chrono::milliseconds timeout);
  static bool wait_matched(fdds::DataReader* r, int n, std::chrono::milliseconds timeout);

 private:
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
};

}  // namespace radreg::dds
