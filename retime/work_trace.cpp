#include "retime/work_trace.h"

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>
#include <zlib.h>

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
constexpr size_t kBlockHeader = 12;  // payload bytes, records, CRC-32

void put_le32(uint8_t* p, uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t le32(const uint8_t* p) {
  return static_cast<uint32_t>(p[0]) | static_cast<uint32_t>(p[1]) << 8 | static_cast<uint32_t>(p[2]) << 16 |
         static_cast<uint32_t>(p[3]) << 24;
}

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

// One event as put_record codes it: its fields and the deltas of its times
// from what the decoder predicts (ps).
struct WorkTraceWriter::Record {
  uint64_t wraps, gap;
  unsigned words, column, handshake, ip_flags;
  bool slot_bound, new_ring, new_clears, raw;
  const IpWork* ip;
  int64_t d_born, d_ip, d_out;
};

void WorkTraceWriter::add(sim::Tick w, sim::Tick r, sim::Tick born, uint64_t index, uint64_t wraps,
                          unsigned words, unsigned column, const IpWork& ip) {
  if (words == 0 || words > 7 || column > 3 || column >= words)
    throw std::logic_error("work trace: event " + std::to_string(n_) + " has " + std::to_string(words) +
                           " words, column word " + std::to_string(column) + ": outside the record's fields");
  if (w < last_w_) throw std::logic_error("work trace: write times went back at event " + std::to_string(n_));
  if (ip.written < last_ip_)
    throw std::logic_error("work trace: IP input times went back at event " + std::to_string(n_));
  if (index < next_index_)
    throw std::logic_error("work trace: input event indices went back at event " + std::to_string(n_));
  Record rec{};
  rec.gap = index - next_index_;
  next_index_ = index + 1;
  // The write waited for (or met) the time item n - depth's slot was freed:
  // a re-timing must free it at the same time (back_end_retimer.h).
  const size_t depth = reads_.size();
  rec.slot_bound = n_ >= depth && w == reads_[n_ % depth] + free_latency_;
  reads_[n_ % depth] = r;
  rec.handshake = add_lost(index, rec.gap);  // the lost events into lost_buf_
  rec.wraps = wraps, rec.words = words, rec.column = column, rec.ip = &ip;
  rec.ip_flags = ip.pre_rotated | ip.rotated << 1 | ip.corner_checked << 2 | ip.corner << 3 | ip.matched << 4 |
                 ip.skipped << 5;
  rec.new_ring = ip.ring && ip.ring != last_ring_;
  rec.new_clears = ip.clears != last_clears_[ip.matched];
  // The sensor time from the last; the latencies (IP input less sensor
  // time, output less IP input) from the last, the output's per IpWork.
  const int64_t ip_latency = static_cast<int64_t>(ip.written) - static_cast<int64_t>(born);
  const int64_t out_latency = static_cast<int64_t>(w) - static_cast<int64_t>(ip.written);
  rec.d_born = static_cast<int64_t>(born) - last_born_;
  rec.d_ip = ip_latency - ip_latency_;
  rec.d_out = out_latency - out_latency_[rec.ip_flags];
  const auto q = static_cast<int64_t>(quantum_);
  rec.raw = rec.d_born % static_cast<int64_t>(sim::kPsPerUs) != 0 || rec.d_ip % q != 0 || rec.d_out % q != 0;
  put_record(rec);
  last_w_ = w, last_ip_ = ip.written;
  last_born_ = static_cast<int64_t>(born), ip_latency_ = ip_latency, out_latency_[rec.ip_flags] = out_latency;
  if (ip.ring) last_ring_ = ip.ring;
  last_clears_[ip.matched] = ip.clears;
  buf_.insert(buf_.end(), lost_buf_.begin(), lost_buf_.end());
  lost_buf_.clear();
  last_any_born_ = static_cast<int64_t>(born);
  ++n_;
  ++block_records_;
  if (buf_.size() >= kFlushAt) flush();
}

uint32_t WorkTraceWriter::shape_of(const Record& r, uint64_t& extras) const {
  extras = (r.wraps ? extra::kWraps : 0) | (r.gap ? extra::kGap : 0) | (r.raw ? extra::kRaw : 0) |
           (r.new_ring ? extra::kRing : 0) | (r.new_clears ? extra::kClears : 0) |
           (r.d_born < 0 ? extra::kBornBack : 0);
  return r.words | r.column << shape::kColumnShift | (r.slot_bound ? shape::kSlotBound : 0) |
         r.handshake << shape::kHandshakeShift | r.ip_flags << shape::kIpShift | (r.ip->ring ? shape::kRing : 0) |
         (extras ? shape::kExtras : 0) | (r.d_born == 0 ? shape::kSameBorn : 0) |
         (r.d_ip == 0 ? shape::kSameIpLatency : 0) | (r.d_out == 0 ? shape::kSameOutLatency : 0);
}

// Its index if the trace named it, else in full (and named from now on
// while the table has room: the decoder keeps the same table).
void WorkTraceWriter::put_shape(uint32_t shape) {
  if (const auto it = shapes_.find(shape); it != shapes_.end()) {
    buf_.push_back(it->second);
    return;
  }
  buf_.push_back(shape::kNew);
  put_varint(buf_, shape);
  if (shapes_.size() < shape::kTable) shapes_.emplace(shape, static_cast<uint8_t>(shapes_.size()));
}

void WorkTraceWriter::put_record(const Record& r) {
  uint64_t extras = 0;
  const uint32_t shape = shape_of(r, extras);
  put_shape(shape);
  if (extras) put_varint(buf_, extras);
  if (r.wraps) put_varint(buf_, r.wraps);
  if (r.gap) put_varint(buf_, r.gap);
  if (r.new_ring) put_varint(buf_, r.ip->ring);
  if (r.new_clears)
    for (const uint16_t c : r.ip->clears) put_varint(buf_, c);
  const int64_t us = r.raw ? 1 : static_cast<int64_t>(sim::kPsPerUs), q = r.raw ? 1 : static_cast<int64_t>(quantum_);
  if (r.d_born) put_varint(buf_, static_cast<uint64_t>(r.d_born < 0 ? -r.d_born : r.d_born) / static_cast<uint64_t>(us));
  if (r.d_ip) put_varint(buf_, zigzag(r.d_ip / q));
  if (r.d_out) put_varint(buf_, zigzag(r.d_out / q));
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
    const int64_t d = static_cast<int64_t>(l.born) - last_any_born_;
    const bool raw = d % static_cast<int64_t>(sim::kPsPerUs) != 0;
    put_varint(lost_buf_, (l.at_sensor ? 1u : 0u) | static_cast<unsigned>(l.handshake) << 1 | (raw ? 8u : 0u));
    put_varint(lost_buf_, zigzag(raw ? d : d / static_cast<int64_t>(sim::kPsPerUs)));
    last_any_born_ = static_cast<int64_t>(l.born);
  }
  if (handshakes_.empty() || handshakes_.front().index != index || handshakes_.front().dropped)
    throw std::logic_error("work trace: event " + std::to_string(index) + " reached the IP without the DVS state "
                           "machine's handshake note");
  const uint8_t h = handshakes_.front().handshake;
  handshakes_.pop_front();
  return h;
}

// The block of the records so far: its header, then its payload.
void WorkTraceWriter::flush() {
  if (buf_.empty()) return;
  const uint32_t crc = static_cast<uint32_t>(::crc32(::crc32(0L, Z_NULL, 0), buf_.data(), static_cast<uInt>(buf_.size())));
  uint8_t head[kBlockHeader];
  put_le32(head, static_cast<uint32_t>(buf_.size()));
  put_le32(head + 4, block_records_);
  put_le32(head + 8, crc);
  file_->write(head, kBlockHeader);
  file_->write(buf_.data(), buf_.size());
  bytes_ += kBlockHeader + buf_.size();
  buf_.clear();
  block_records_ = 0;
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

namespace {

// The versions before this one, each refused with what it lacks.
const char* old_version(const std::string& head) {
  if (head == "edflow-vp work trace 1\n")
    return "a version 1 trace (without the EDFLOW IP's work, recorded before the chain re-timer)";
  if (head == "edflow-vp work trace 2\n")
    return "a version 2 trace (without the front end's AER handshakes and lost events, recorded before the "
           "front-end re-timer)";
  if (head == "edflow-vp work trace 3\n")
    return "a version 3 trace (its records coded without predictions and block checksums, before version 4's)";
  return nullptr;
}

}  // namespace

WorkTrace WorkTrace::load(const std::string& path) {
  const auto bad = [&path](const std::string& what) {
    return std::runtime_error("work trace " + path + ": " + what);
  };
  std::ifstream in(path, std::ios::binary);
  if (!in) throw bad("cannot open it");
  in.seekg(0, std::ios::end);
  const auto size = static_cast<uint64_t>(in.tellg());
  in.seekg(0);
  const std::string magic = std::string(kTraceMagic) + "\n";
  std::string head(std::min<uint64_t>(size, magic.size()), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  if (const char* old = old_version(head)) throw bad(std::string(old) + ": record it again with run --record-work");
  if (head != magic) throw bad("not a work trace (no \"" + std::string(kTraceMagic) + "\" line)");
  std::string key_line;
  if (!std::getline(in, key_line) || in.eof()) throw bad("cut short (no key)");
  const uint64_t from = magic.size() + key_line.size() + 1;
  if (size < from + 8) throw bad("cut short (no footer)");
  uint8_t len[8];
  in.seekg(static_cast<std::streamoff>(size - 8));
  in.read(reinterpret_cast<char*>(len), 8);
  uint64_t flen = 0;
  for (int i = 0; i < 8; ++i) flen |= static_cast<uint64_t>(len[i]) << (8 * i);
  if (flen > size - 8 - from) throw bad("cut short (footer length " + std::to_string(flen) + ")");
  std::string foot(flen, '\0');
  in.seekg(static_cast<std::streamoff>(size - 8 - flen));
  in.read(foot.data(), static_cast<std::streamsize>(flen));
  WorkTrace t;
  t.path_ = path;
  t.key_ = json::parse(key_line, nullptr, false);
  t.footer_ = json::parse(foot, nullptr, false);
  if (t.key_.is_discarded() || !t.key_.is_object()) throw bad("its key is not JSON");
  if (t.footer_.is_discarded() || !t.footer_.is_object()) throw bad("its footer is not JSON (cut short?)");
  // The numbers load and the decoder read (value() would throw json's
  // own error for another type).
  if (t.key_.contains("time_quantum_ps") && !t.key_["time_quantum_ps"].is_number_unsigned())
    throw bad("its key's time_quantum_ps is not a count of ps");
  for (const char* n : {"events", "record_bytes"})
    if (t.footer_.contains(n) && !t.footer_[n].is_number_unsigned())
      throw bad(std::string("its footer's ") + n + " is not a count");
  t.quantum_ = t.key_.value("time_quantum_ps", sim::Tick{1});
  if (t.quantum_ == 0) throw bad("time_quantum_ps is 0");
  const json after = t.footer_.value("lost_after", json::array());
  if (!after.is_array()) throw bad("its footer's lost_after is not a list");
  for (const json& l : after) {
    if (!l.is_array() || l.size() != 4 || !l[0].is_number_unsigned() || !l[1].is_number_unsigned() ||
        !l[2].is_number_unsigned() || l[2].get<uint64_t>() > 2 || !l[3].is_boolean())
      throw bad("its footer's lost_after holds a malformed entry: " + l.dump());
    t.lost_after_.push_back({l[0].get<uint64_t>(), l[1].get<sim::Tick>(), l[2].get<uint8_t>(), l[3].get<bool>()});
  }
  if (size - 8 - flen - from != t.record_bytes())
    throw bad(fmt::format("its blocks take {} bytes where its footer says {} (cut short?)", size - 8 - flen - from,
                          t.record_bytes()));
  t.read_blocks(in, from, size - 8 - flen);
  return t;
}

// The blocks in [from, to) of the file: each header in bounds, each
// payload's checksum right, every record well formed and counted.
void WorkTrace::read_blocks(std::istream& in, uint64_t from, uint64_t to) {
  const auto bad = [this](const std::string& what) { return std::runtime_error("work trace " + path_ + ": " + what); };
  in.seekg(static_cast<std::streamoff>(from));
  records_.reserve(to - from);
  WorkTraceDecoder d(quantum_);
  WorkItem it;
  uint64_t n = 0, block = 0;
  for (uint64_t at = from; at < to; ++block) {
    const std::string where = fmt::format("block {} (at byte {}, from event {})", block, at, n);
    uint8_t head[kBlockHeader];
    if (to - at < kBlockHeader) throw bad(where + ": cut short in its header");
    in.read(reinterpret_cast<char*>(head), kBlockHeader);
    const uint32_t bytes = le32(head), records = le32(head + 4), crc = le32(head + 8);
    if (bytes > to - at - kBlockHeader)
      throw bad(fmt::format("{}: holds {} bytes but {} are left before the footer (cut short?)", where, bytes,
                            to - at - kBlockHeader));
    const size_t start = records_.size();
    records_.resize(start + bytes);
    uint8_t* const p = records_.data() + start;
    if (!in.read(reinterpret_cast<char*>(p), bytes)) throw bad(where + ": cannot be read");
    if (static_cast<uint32_t>(::crc32(::crc32(0L, Z_NULL, 0), p, bytes)) != crc)
      throw bad(where + ": its checksum does not match its bytes (the trace is corrupt)");
    d.input(p, p + bytes);
    uint64_t k = 0;
    for (; d.more(); ++k, ++n) {
      const uint8_t* const rec = d.at();
      if (!d.next(it))
        throw bad(fmt::format("{}: event {} (byte {} of the block): {}", where, n, rec - p, d.error()));
    }
    if (k != records) throw bad(fmt::format("{}: {} records where its header says {}", where, k, records));
    at += kBlockHeader + bytes;
  }
  if (n != events()) throw bad(std::to_string(n) + " records where its footer says " + std::to_string(events()));
}

}  // namespace edflow::retime
