#include "retime/work_trace.h"

#include <fstream>
#include <iterator>
#include <stdexcept>

#include "common/output_file.h"

namespace edflow::retime {

using nlohmann::json;

namespace {

void put_varint(std::vector<uint8_t>& b, uint64_t v) {
  while (v >= 0x80) {
    b.push_back(static_cast<uint8_t>(v | 0x80));
    v >>= 7;
  }
  b.push_back(static_cast<uint8_t>(v));
}

uint64_t zigzag(int64_t d) { return (static_cast<uint64_t>(d) << 1) ^ static_cast<uint64_t>(d >> 63); }

constexpr size_t kFlushAt = 1 << 16;

}  // namespace

WorkTraceWriter::WorkTraceWriter(const std::string& path, const json& key, size_t out_depth,
                                 sim::Tick free_latency, sim::Tick quantum)
    : file_(std::make_unique<output::OutputFile>(path)),
      reads_(out_depth, 0),
      free_latency_(free_latency),
      quantum_(quantum ? quantum : 1) {
  if (out_depth == 0) throw std::invalid_argument("work trace: the IP output FIFO has depth 0");
  file_->write(std::string(kTraceMagic) + "\n" + key.dump() + "\n");
  buf_.reserve(kFlushAt + 64);
}

WorkTraceWriter::~WorkTraceWriter() = default;

void WorkTraceWriter::add(sim::Tick w, sim::Tick r, sim::Tick born, uint64_t index, uint64_t wraps,
                          unsigned words, unsigned column, const IpWork& ip) {
  if (words == 0 || words > 7 || column > 3 || column >= words)
    throw std::logic_error("work trace: event " + std::to_string(n_) + " has " + std::to_string(words) +
                           " words, column word " + std::to_string(column) + ": outside the record's fields");
  if (w < last_w_) throw std::logic_error("work trace: write times went back at event " + std::to_string(n_));
  if (index < next_index_)
    throw std::logic_error("work trace: input event indices went back at event " + std::to_string(n_));
  const uint64_t gap = index - next_index_;
  next_index_ = index + 1;
  // The write waited for (or met) the time item n - depth's slot was freed:
  // a re-timing must free it at the same time (back_end_retimer.h).
  const size_t depth = reads_.size();
  const bool slot_bound = n_ >= depth && w == reads_[n_ % depth] + free_latency_;
  reads_[n_ % depth] = r;
  const sim::Tick dw = w - last_w_;
  const int64_t db = static_cast<int64_t>(born) - static_cast<int64_t>(last_born_);
  const bool raw = dw % quantum_ != 0 || db % static_cast<int64_t>(sim::kPsPerUs) != 0;
  const uint64_t extras = (wraps ? 1 : 0) | (gap ? 2 : 0);
  const uint8_t handshake = add_lost(index, gap);  // the lost events into lost_buf_
  buf_.push_back(static_cast<uint8_t>(words | column << 3 | (extras ? 0x20 : 0) | (slot_bound ? 0x40 : 0) |
                                      (raw ? 0x80 : 0)));
  if (extras) put_varint(buf_, extras);
  if (wraps) put_varint(buf_, wraps);
  if (gap) put_varint(buf_, gap);
  put_varint(buf_, raw ? dw : dw / quantum_);
  put_varint(buf_, zigzag(raw ? db : db / static_cast<int64_t>(sim::kPsPerUs)) << 2 | handshake);
  last_w_ = w;
  last_born_ = born;
  add_ip(ip);
  buf_.insert(buf_.end(), lost_buf_.begin(), lost_buf_.end());
  lost_buf_.clear();
  last_any_born_ = born;
  ++n_;
  if (buf_.size() >= kFlushAt) flush();
}

void WorkTraceWriter::add_ip(const IpWork& ip) {
  if (ip.written < last_ip_)
    throw std::logic_error("work trace: IP input times went back at event " + std::to_string(n_));
  const sim::Tick dw = ip.written - last_ip_;
  const bool new_ring = ip.ring && ip.ring != last_ring_;
  const bool new_clears = ip.clears != last_clears_;
  const bool raw = dw % quantum_ != 0;
  const uint64_t extras = (new_ring ? 1 : 0) | (new_clears ? 2 : 0) | (raw ? 4 : 0);
  buf_.push_back(static_cast<uint8_t>(ip.pre_rotated | ip.rotated << 1 | ip.corner_checked << 2 | ip.corner << 3 |
                                      ip.matched << 4 | ip.skipped << 5 | (ip.ring ? 0x40 : 0) |
                                      (extras ? 0x80 : 0)));
  if (extras) put_varint(buf_, extras);
  if (new_ring) put_varint(buf_, ip.ring);
  if (new_clears)
    for (const uint16_t c : ip.clears) put_varint(buf_, c);
  put_varint(buf_, raw ? dw : dw / quantum_);
  last_ip_ = ip.written;
  if (ip.ring) last_ring_ = ip.ring;
  last_clears_ = ip.clears;
}

void WorkTraceWriter::note_handshake(uint64_t index, sim::Tick born, uint8_t handshake, bool dropped) {
  handshakes_.push_back({index, born, handshake, dropped});
}

void WorkTraceWriter::note_sensor_loss(uint64_t index, sim::Tick born) {
  sensor_lost_.push_back({index, born, 0, true});
}

// The next lost event in index order: a sensor loss or a DVS FIFO drop.
LostEvent WorkTraceWriter::next_lost() {
  if (!sensor_lost_.empty() && (handshakes_.empty() || sensor_lost_.front().index < handshakes_.front().index)) {
    const LostEvent l = sensor_lost_.front();
    sensor_lost_.pop_front();
    return l;
  }
  if (handshakes_.empty() || !handshakes_.front().dropped)
    throw std::logic_error("work trace: an input event is missing before the IP and neither the sensor nor the DVS "
                           "state machine lost it");
  const Handshake h = handshakes_.front();
  handshakes_.pop_front();
  return {h.index, h.born, h.handshake, false};
}

uint8_t WorkTraceWriter::add_lost(uint64_t index, uint64_t gap) {
  for (uint64_t i = index - gap; i < index; ++i) {
    const LostEvent l = next_lost();
    if (l.index != i) throw std::logic_error("work trace: the front end's notes skip input event " + std::to_string(i));
    put_varint(lost_buf_, (l.at_sensor ? 1u : 0u) | static_cast<unsigned>(l.handshake) << 1);
    put_varint(lost_buf_, zigzag(static_cast<int64_t>(l.born) - static_cast<int64_t>(last_any_born_)));
    last_any_born_ = l.born;
  }
  if (handshakes_.empty() || handshakes_.front().index != index || handshakes_.front().dropped)
    throw std::logic_error("work trace: event " + std::to_string(index) + " reached the IP without the DVS state "
                           "machine's handshake note");
  const uint8_t h = handshakes_.front().handshake;
  handshakes_.pop_front();
  return h;
}

void WorkTraceWriter::flush() {
  file_->write(buf_.data(), buf_.size());
  bytes_ += buf_.size();
  buf_.clear();
}

void WorkTraceWriter::finish(const json& footer) {
  flush();
  json f = footer;
  json after = json::array();
  while (!sensor_lost_.empty() || !handshakes_.empty()) {
    const LostEvent l = next_lost();
    after.push_back({l.index, l.born, l.handshake, l.at_sensor});
  }
  f["lost_after"] = after;
  f["events"] = n_;
  f["record_bytes"] = bytes_;
  const std::string s = f.dump();
  file_->write(s);
  uint8_t len[8];
  for (int i = 0; i < 8; ++i) len[i] = static_cast<uint8_t>(static_cast<uint64_t>(s.size()) >> (8 * i));
  file_->write(len, 8);
  file_->commit();
}

WorkTrace WorkTrace::load(const std::string& path) {
  const auto bad = [&path](const std::string& what) {
    return std::runtime_error("work trace " + path + ": " + what);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw bad("cannot open it");
  const std::string all((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string magic = std::string(kTraceMagic) + "\n";
  if (all.compare(0, 22, "edflow-vp work trace 1") == 0 && all.size() > 22 && all[22] == '\n')
    throw bad("a version 1 trace (without the EDFLOW IP's work, recorded before the chain re-timer): record it "
              "again with run --record-work");
  if (all.compare(0, 22, "edflow-vp work trace 2") == 0 && all.size() > 22 && all[22] == '\n')
    throw bad("a version 2 trace (without the front end's AER handshakes and lost events, recorded before the front-end "
              "re-timer): record it again with run --record-work");
  if (all.compare(0, magic.size(), magic) != 0) throw bad("not a work trace (no \"" + std::string(kTraceMagic) + "\" line)");
  const size_t key_end = all.find('\n', magic.size());
  if (key_end == std::string::npos || all.size() < key_end + 1 + 8) throw bad("cut short (no key or footer)");
  uint64_t flen = 0;
  for (int i = 0; i < 8; ++i) flen |= static_cast<uint64_t>(static_cast<uint8_t>(all[all.size() - 8 + i])) << (8 * i);
  if (flen > all.size() - 8 - (key_end + 1)) throw bad("cut short (footer length " + std::to_string(flen) + ")");
  WorkTrace t;
  t.path_ = path;
  t.key_ = json::parse(all.substr(magic.size(), key_end - magic.size()), nullptr, false);
  t.footer_ = json::parse(all.substr(all.size() - 8 - flen, flen), nullptr, false);
  if (t.key_.is_discarded() || !t.key_.is_object()) throw bad("its key is not JSON");
  if (t.footer_.is_discarded() || !t.footer_.is_object()) throw bad("its footer is not JSON (cut short?)");
  const auto* b = reinterpret_cast<const uint8_t*>(all.data());
  t.records_.assign(b + key_end + 1, b + all.size() - 8 - flen);
  t.quantum_ = t.key_.value("time_quantum_ps", sim::Tick{1});
  const json after = t.footer_.value("lost_after", json::array());
  if (!after.is_array()) throw bad("its footer's lost_after is not a list");
  for (const json& l : after) {
    if (!l.is_array() || l.size() != 4 || !l[0].is_number_unsigned() || !l[1].is_number_unsigned() ||
        !l[2].is_number_unsigned() || l[2].get<uint64_t>() > 2 || !l[3].is_boolean())
      throw bad("its footer's lost_after holds a malformed entry: " + l.dump());
    t.lost_after_.push_back({l[0].get<uint64_t>(), l[1].get<sim::Tick>(), l[2].get<uint8_t>(), l[3].get<bool>()});
  }
  if (t.quantum_ == 0) throw bad("time_quantum_ps is 0");
  if (t.records_.size() != t.footer_.value("record_bytes", uint64_t{0})) throw bad("record bytes differ from its footer's count");
  uint64_t n = 0;
  t.for_each([&n](const WorkItem&) { ++n; });
  if (n != t.events()) throw bad(std::to_string(n) + " records where its footer says " + std::to_string(t.events()));
  return t;
}

}  // namespace edflow::retime
