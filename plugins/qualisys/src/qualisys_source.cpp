// The qualisys SensorSource: handshake, reader thread, label mapping, the tissue transform.
#include "qualisys_source.hpp"

#include <cmath>
#include <string_view>

#include <Eigen/Dense>
#include <softafford/config_error.hpp>

#include "marker_association.hpp"
#include "qtm_labels.hpp"

namespace softafford::qualisys {
namespace {

constexpr const char* kSource = "qualisys";
constexpr int kNewestMinor = 28, kOldestMinor = 8;  // 3D as float32 needs protocol >= 1.8

bool startsWith(std::string_view s, std::string_view prefix) {
  return s.substr(0, prefix.size()) == prefix;
}

std::vector<std::string> readLabels(const Value& params) {
  const bool unlabelled = params.getString("component") == "3DNoLabels";
  if (unlabelled) {
    if (params.has("labels"))
      throw params.errorAt("labels",
                           "not used with component 3DNoLabels (markers are associated by "
                           "position); remove it, or use component 3D",
                           kSource);
    return {};
  }
  if (!params.has("labels"))
    throw params.error("labels: required with component 3D (one QTM label per pipeline marker)",
                       kSource);
  const Value& v = params.at("labels");
  if (v.type() != Value::Type::List) throw v.error("a list of QTM label names", kSource);
  std::vector<std::string> labels;
  for (const Value& item : v.asList()) {
    if (item.type() != Value::Type::String || item.asString().empty())
      throw item.error("a non-empty QTM label name", kSource);
    for (const auto& seen : labels)
      if (seen == item.asString()) throw item.error("label listed twice", kSource);
    labels.push_back(item.asString());
  }
  return labels;
}

}  // namespace

QualisysSource::QualisysSource(const Value& params, const PluginContext& context)
    : params_(params),
      logger_(context.logger),
      host_(params.getString("host")),
      port_(static_cast<int>(params.getInt("port"))),
      frequency_(static_cast<int>(params.getInt("frequency"))),
      labels_(readLabels(params)),
      unlabelled_(params.getString("component") == "3DNoLabels"),
      gate_(params.getReal("association_gate")),
      connect_timeout_(params.getReal("connect_timeout")),
      frame_timeout_(params.getReal("frame_timeout")),
      reconnect_min_(params.getReal("reconnect_min")),
      reconnect_max_(params.getReal("reconnect_max")) {
  const Vector r = params.getVector("rotation");
  rotation_ = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r.data());
  translation_ = params.getVector("translation");
  const double orthogonality =
      (rotation_.transpose() * rotation_ - Eigen::Matrix3d::Identity()).norm();
  if (orthogonality > 1e-6 || rotation_.determinant() < 0)
    throw params.errorAt("rotation",
                         "not a proper rotation (|R^T R - I| = " + std::to_string(orthogonality) +
                             ", det R = " + std::to_string(rotation_.determinant()) + ")",
                         kSource);
  if (reconnect_max_ < reconnect_min_)
    throw params.errorAt("reconnect_max", "smaller than reconnect_min", kSource);
  limits_.max_packet_size = static_cast<std::size_t>(params.getInt("max_packet_size"));
}

QualisysSource::~QualisysSource() {
  stop();
}

void QualisysSource::configureMarkers(int dimension, const Vector& rest_positions) {
  if (dimension != 2 && dimension != 3)
    throw params_.error("tracks markers in 2D or 3D pipelines only", kSource);
  const auto count = static_cast<std::size_t>(rest_positions.size() / dimension);
  if (unlabelled_) {
    expected_.assign(count, Eigen::Vector3d::Zero());
    for (std::size_t i = 0; i < count; ++i)
      expected_[i].head(dimension) =
          rest_positions.segment(dimension * static_cast<Index>(i), dimension);
  } else if (count != labels_.size())
    throw params_.errorAt("labels",
                          std::to_string(labels_.size()) + " labels for the pipeline's " +
                              std::to_string(count) + " markers (one label per marker)",
                          kSource);
  dimension_ = dimension;
  marker_count_ = static_cast<int>(count);
}

void QualisysSource::log(LogLevel level, const std::string& message) {
  logger_->log(level, kSource, message);
}

void QualisysSource::start() {
  if (dimension_ == 0) throw RuntimeFault("qualisys: start() before configureMarkers()");
  stopping_ = false;
  connection_ = std::make_unique<QtmConnection>(limits_, [this] { return stopping_.load(); });
  try {
    handshake(*connection_);
  } catch (const QtmError& e) {
    connection_->close();
    throw RuntimeFault(std::string("qualisys: ") + e.what());
  }
  reader_ = std::thread([this] { readerLoop(); });
  // The stream is open when frames flow: the run's first step needs one (sensor_timeout).
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(connect_timeout_));
  for (;;) {
    {
      std::lock_guard lock(mutex_);
      if (has_frame_) return;
    }
    if (std::chrono::steady_clock::now() > deadline) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  stop();
  throw RuntimeFault("qualisys: connected to " + host_ + ":" + std::to_string(port_) +
                     " but no 3D frame arrived within connect_timeout (" +
                     std::to_string(connect_timeout_) + " s)");
}

void QualisysSource::stop() noexcept {
  if (!reader_.joinable()) return;
  {
    std::lock_guard lock(sleep_mutex_);
    stopping_ = true;
  }
  sleep_cv_.notify_all();
  reader_.join();
  if (connection_ && connection_->isOpen()) {
    try {
      connection_->sendCommand("StreamFrames Stop", std::chrono::duration<double>(0.5), false);
    } catch (const std::exception&) {
    }
    connection_->close();
    log(LogLevel::Info, "stream stopped and disconnected");
  }
}

Packet QualisysSource::awaitReply(QtmConnection& connection, const char* what) {
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(connect_timeout_);
  for (;;) {
    const std::chrono::duration<double> left = deadline - std::chrono::steady_clock::now();
    if (left.count() <= 0) throw QtmError(std::string("no reply to ") + what);
    Packet p = connection.receive(left);
    if (p.type() == PacketType::Event) {  // may come between any command and its reply
      const auto event = parseEventBody(p.body());
      std::lock_guard lock(mutex_);
      ++stats_.events;
      if (event) stats_.last_event = *event;
      continue;
    }
    if (p.type() == PacketType::Data || p.type() == PacketType::NoMoreData) continue;
    return p;
  }
}

void QualisysSource::handshake(QtmConnection& c) {
  const std::chrono::duration<double> timeout(connect_timeout_);
  c.connect(host_, port_, timeout);
  Packet welcome = awaitReply(c, "the connection (welcome)");
  if (welcome.type() != PacketType::Command ||
      !startsWith(bodyText(welcome.body()), "QTM RT Interface connected"))
    throw QtmError("unexpected welcome: '" + bodyText(welcome.body()).substr(0, 80) + "'");

  std::string version;
  for (int minor = kNewestMinor; minor >= kOldestMinor && version.empty(); --minor) {
    const std::string v = "1." + std::to_string(minor);
    c.sendCommand("Version " + v, timeout);
    Packet reply = awaitReply(c, "Version");
    const std::string text = bodyText(reply.body());
    if (reply.type() == PacketType::Command && startsWith(text, "Version set to"))
      version = v;
    else if (reply.type() != PacketType::Error)
      throw QtmError("unexpected reply to 'Version " + v + "': '" + text.substr(0, 80) + "'");
  }
  if (version.empty()) throw QtmError("QTM accepts no protocol version from 1.28 down to 1.8");

  const std::string rate =
      frequency_ > 0 ? "Frequency:" + std::to_string(frequency_) : std::string("AllFrames");
  if (unlabelled_) {  // no labels to map: the markers are associated by position
    c.sendCommand("StreamFrames " + rate + " 3DNoLabels", timeout);  // success has no reply
    std::lock_guard lock(mutex_);
    ++stats_.connections;
    stats_.version = version;
    log(LogLevel::Info, "connected to " + host_ + ":" + std::to_string(port_) + ", protocol " +
                            version + ", streaming unlabelled 3D at " + rate);
    return;
  }
  c.sendCommand("GetParameters 3D", timeout);
  Packet xml = awaitReply(c, "GetParameters 3D");
  if (xml.type() != PacketType::Xml)
    throw QtmError("GetParameters 3D: '" + bodyText(xml.body()).substr(0, 80) + "'");
  std::string error;
  const auto qtm_labels = parse3DLabels(bodyText(xml.body()), error);
  if (!qtm_labels) throw QtmError("GetParameters 3D: " + error);
  std::vector<int> slot;
  for (const auto& label : labels_) {
    int found = -1;
    for (std::size_t j = 0; j < qtm_labels->size() && found < 0; ++j)
      if ((*qtm_labels)[j] == label) found = static_cast<int>(j);
    if (found < 0) {
      std::string known;
      for (const auto& l : *qtm_labels) known += (known.empty() ? "" : ", ") + l;
      throw QtmError("label '" + label + "' is not among QTM's 3D labels [" + known + "]");
    }
    slot.push_back(found);
  }
  slot_ = std::move(slot);

  c.sendCommand("StreamFrames " + rate + " 3D", timeout);  // success has no reply
  {
    std::lock_guard lock(mutex_);
    ++stats_.connections;
    stats_.version = version;
  }
  log(LogLevel::Info, "connected to " + host_ + ":" + std::to_string(port_) + ", protocol " +
                          version + ", " + std::to_string(qtm_labels->size()) +
                          " labels, streaming 3D at " + rate);
}

void QualisysSource::reject(const std::string& why) {
  std::uint64_t n;
  {
    std::lock_guard lock(mutex_);
    n = ++stats_.rejected;
  }
  // Every rejection counts; the log gets the first ten and then every power of two.
  if (n <= 10 || (n & (n - 1)) == 0)
    logger_->log(LogLevel::Error, kSource,
                 "packet rejected (" + std::to_string(n) + " so far): " + why);
}

void QualisysSource::accept(const Packet& p) {
  DataFrame data;
  if (auto error = parseDataPacket(p.bytes, data, limits_)) return reject(*error);
  const int d = dimension_;
  const int e = marker_count_;
  Vector positions = Vector::Zero(d * e);
  std::vector<bool> valid(e, false);
  auto toTissue = [&](float x, float y, float z) {
    return Eigen::Vector3d(rotation_ * (Eigen::Vector3d(x, y, z) * 1e-3) + translation_);
  };
  if (unlabelled_) {
    if (!data.has_3d_no_labels) return reject("Data packet without a 3DNoLabels component");
    std::vector<Eigen::Vector3d> seen;
    seen.reserve(data.unlabelled.size());
    for (const UnlabelledMarker& m : data.unlabelled) seen.push_back(toTissue(m.x, m.y, m.z));
    const std::vector<int> match = associateMarkers(expected_, seen, gate_, d);
    for (int i = 0; i < e; ++i) {
      if (match[i] < 0 || !seen[match[i]].allFinite()) continue;
      expected_[i] = seen[match[i]];
      positions.segment(d * i, d) = expected_[i].head(d);
      valid[i] = true;
    }
  }
  if (!unlabelled_ && !data.has_3d) return reject("Data packet without a 3D component");
  for (int i = 0; i < e && !unlabelled_; ++i) {
    const auto s = static_cast<std::size_t>(slot_[i]);
    if (s >= data.markers.size()) continue;  // fewer markers than labels: not seen
    const Marker3D& m = data.markers[s];
    if (!std::isfinite(m.x) || !std::isfinite(m.y) || !std::isfinite(m.z)) continue;
    const Eigen::Vector3d p_tissue = toTissue(m.x, m.y, m.z);
    positions.segment(d * i, d) = p_tissue.head(d);
    valid[i] = true;
  }
  std::lock_guard lock(mutex_);
  frame_.frame = data.frame_number;
  frame_.positions = std::move(positions);
  frame_.valid = std::move(valid);
  received_ = std::chrono::steady_clock::now();
  has_frame_ = true;
  ++stats_.frames;
}

void QualisysSource::stream(QtmConnection& c) {
  const std::chrono::duration<double> timeout(frame_timeout_);
  while (!stopping_) {
    Packet p = c.receive(timeout);
    switch (p.type()) {
      case PacketType::Data:
        accept(p);
        break;
      case PacketType::Event: {
        const auto event = parseEventBody(p.body());
        if (!event) {
          reject("Event packet of " + std::to_string(p.bytes.size()) + " bytes (expected 9)");
          break;
        }
        std::lock_guard lock(mutex_);
        ++stats_.events;
        stats_.last_event = *event;
        break;
      }
      case PacketType::Error:
        log(LogLevel::Warning, "QTM error: " + bodyText(p.body()).substr(0, 200));
        break;
      case PacketType::NoMoreData:
        log(LogLevel::Warning, "QTM sent NoMoreData (measurement stopped)");
        break;
      default:
        break;  // replies to nothing we asked: ignored
    }
  }
}

bool QualisysSource::sleepFor(double seconds) {
  std::unique_lock lock(sleep_mutex_);
  return !sleep_cv_.wait_for(lock, std::chrono::duration<double>(seconds),
                             [this] { return stopping_.load(); });
}

void QualisysSource::readerLoop() {
  double backoff = reconnect_min_;
  bool connected = true;  // start() has completed the first handshake
  while (!stopping_) {
    try {
      if (!connected) {
        handshake(*connection_);
        connected = true;
        backoff = reconnect_min_;
      }
      stream(*connection_);
    } catch (const QtmCancelled&) {
      return;  // stopping: stop() sends StreamFrames Stop on the open socket
    } catch (const QtmError& e) {
      connection_->close();
      if (stopping_) return;
      if (connected) {
        std::lock_guard lock(mutex_);
        ++stats_.connection_losses;
      }
      connected = false;
      log(LogLevel::Error, std::string("connection lost: ") + e.what() + "; reconnecting in " +
                               std::to_string(backoff) + " s");
      if (!sleepFor(backoff)) return;
      backoff = std::min(2 * backoff, reconnect_max_);
    }
  }
}

std::optional<MarkerFrame> QualisysSource::latest(double now) {
  std::lock_guard lock(mutex_);
  if (!has_frame_) return std::nullopt;
  MarkerFrame out = frame_;
  const std::chrono::duration<double> age = std::chrono::steady_clock::now() - received_;
  out.timestamp = now - age.count();
  return out;
}

QualisysStats QualisysSource::stats() const {
  std::lock_guard lock(mutex_);
  return stats_;
}

}  // namespace softafford::qualisys
