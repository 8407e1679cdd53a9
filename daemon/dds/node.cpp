#include "dds/node.hpp"

#include "dds/reader.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastrtps/types/TypesBase.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

namespace radreg::dds {

using eprosima::fastrtps::types::ReturnCode_t;

std::string default_participant_profile(const std::string& profiles_file) {
  std::ifstream in(profiles_file);
  if (!in) throw DdsError("cannot read Fast DDS profiles '" + profiles_file + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string xml = ss.str();
  for (std::size_t a; (a = xml.find("<!--")) != std::string::npos;) {  // comments may hold example tags
    const std::size_t b = xml.find("-->", a);
    xml.erase(a, b == std::string::npos ? std::string::npos : b + 3 - a);
  }
  static const std::regex tag(R"(<participant\b([^>]*)>)");
  static const std::regex is_default(R"(\bis_default_profile\s*=\s*["']true["'])");
  static const std::regex name(R"(\bprofile_name\s*=\s*["']([^"']+)["'])");
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), tag); it != std::sregex_iterator(); ++it) {
    const std::string attrs = (*it)[1];
    std::smatch m;
    if (std::regex_search(attrs, is_default) && std::regex_search(attrs, m, name)) return m[1];
  }
  return {};
}

std::string check_profiles(const std::string& profiles_file, const std::string& participant_profile) {
  if (!std::ifstream(profiles_file)) return "cannot read '" + profiles_file + "'";
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(profiles_file) != ReturnCode_t::RETCODE_OK)
    return "'" + profiles_file + "' is not a Fast DDS profiles file Fast DDS can load";
  std::string profile = participant_profile;
  if (profile.empty()) profile = default_participant_profile(profiles_file);
  if (profile.empty()) return "'" + profiles_file + "' has no participant profile with is_default_profile=\"true\": name one (participant_profile)";
  fdds::DomainParticipantQos q;
  if (factory->get_participant_qos_from_profile(profile, q) != ReturnCode_t::RETCODE_OK)
    return "no participant profile '" + profile + "' in '" + profiles_file + "'";
  return {};
}

Node::Node(const NodeOptions& opt) {
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  if (!opt.profiles_file.empty()) {
    if (factory->load_XML_profiles_file(opt.profiles_file) != ReturnCode_t::RETCODE_OK)
      throw DdsError("cannot load Fast DDS profiles from '" + opt.profiles_file + "'");
  }
  if (opt.domain_id < 0 || opt.domain_id > 232) throw DdsError("domain id must be in 0..232");
  fdds::DomainParticipantQos pqos;
  std::string profile = opt.participant_profile;
  if (profile.empty() && !opt.profiles_file.empty()) {
    // Fast DDS 2.9 applies a file's is_default_profile only to the file it loads by itself
    // (FASTRTPS_DEFAULT_PROFILES_FILE), not to one given to load_XML_profiles_file.
    profile = default_participant_profile(opt.profiles_file);
    if (profile.empty())
      throw DdsError("'" + opt.profiles_file +
                     "' has no participant profile with is_default_profile=\"true\": name one (participant_profile)");
  }
  if (!profile.empty()) {
    if (factory->get_participant_qos_from_profile(profile, pqos) != ReturnCode_t::RETCODE_OK)
      throw DdsError("no participant profile '" + profile + "' in '" + opt.profiles_file + "'");
  } else {
    factory->get_default_participant_qos(pqos);
  }
  pqos.name(opt.name);
  participant_ = factory->create_participant(static_cast<fdds::DomainId_t>(opt.domain_id), pqos);
  if (!participant_) throw DdsError("cannot create a DDS participant on domain " + std::to_string(opt.domain_id));
  publisher_ = participant_->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw DdsError("cannot create publisher/subscriber");
}

Node::~Node() {
  if (participant_) {
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
}

fdds::Topic* Node::topic(const std::string& name, fdds::TypeSupport type) {
  if (auto* d = participant_->lookup_topicdescription(name)) return dynamic_cast<fdds::Topic*>(d);
  if (participant_->find_type(type.get_type_name()).empty()) {
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
      throw DdsError("cannot register type " + type.get_type_name());
  }
  auto* t = participant_->create_topic(name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("cannot create topic " + name);
  return t;
}

namespace {
template <class Qos>
void apply(Qos& q, Stream s, int depth) {
  q.reliability().kind = s == Stream::kTracks ? fdds::BEST_EFFORT_RELIABILITY_QOS : fdds::RELIABLE_RELIABILITY_QOS;
  q.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  q.resource_limits().max_instances = 20000;
  if (s == Stream::kSamples || s == Stream::kTracks) {
    q.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    q.history().depth = depth;
    q.resource_limits().max_samples_per_instance = depth;
    q.resource_limits().max_samples = 0;  // unlimited: bounded by instances x depth
  } else {
    q.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
    q.history().depth = 1;
    q.resource_limits().max_samples_per_instance = 1;
    q.resource_limits().max_samples = 0;
  }
  q.resource_limits().allocated_samples = 100;
  // No data-sharing: Fast DDS 2.9 would use it by itself between processes of one host, leaves
  // its segments in /dev/shm, and its listener can spin after an overload (fixed upstream after
  // 2.9). Same-host speed comes from the profile's SHM transport instead.
  q.data_sharing().off();
}
}  // namespace

fdds::DataWriter* Node::writer(fdds::Topic* t, Stream s, int depth) {
  fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
  apply(q, s, depth);
  q.publish_mode().kind = fdds::SYNCHRONOUS_PUBLISH_MODE;
  auto* w = publisher_->create_datawriter(t, q);
  if (!w) throw DdsError("cannot create a writer on " + t->get_name());
  return w;
}

fdds::DataReader* Node::reader(fdds::Topic* t, Stream s, fdds::DataReaderListener* l, int depth) {
  fdds::DataReaderQos q = fdds::DATAREADER_QOS_DEFAULT;
  apply(q, s, depth);
  auto* r = subscriber_->create_datareader(t, q, l, listener_mask());
  if (!r) throw DdsError("cannot create a reader on " + t->get_name());
  return r;
}

bool Node::wait_matched(fdds::DataWriter* w, int n, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    fdds::PublicationMatchedStatus st;
    w->get_publication_matched_status(st);
    if (st.current_count >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

bool Node::wait_matched(fdds::DataReader* r, int n, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    fdds::SubscriptionMatchedStatus st;
    r->get_subscription_matched_status(st);
    if (st.current_count >= n) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

}  // namespace radreg::dds
