// The decoder of a work trace's records (version 4, work_trace.h has the
// format): one record at a time, the state that predicts the next (the
// shape table, the last latencies) carried from record to record and from
// block to block. Stays inside the bytes it is given, and says what is
// wrong with a record that is not well formed (WorkTrace::load names the
// file, the block and the record).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "retime/work_item.h"
#include "sim/tick.h"

namespace edflow::retime {

// A record's shape: the fields that repeat from event to event, coded as
// one byte (an index into the shapes seen so far) in the common case.
namespace shape {
inline constexpr uint32_t kWords = 0x7, kColumnShift = 3, kSlotBound = 1u << 5, kHandshakeShift = 6;
inline constexpr uint32_t kIpShift = 8;  // IpWork's six flags, bits 8-13
inline constexpr uint32_t kRing = 1u << 14, kExtras = 1u << 15;
inline constexpr uint32_t kSameBorn = 1u << 16, kSameIpLatency = 1u << 17, kSameOutLatency = 1u << 18;
inline constexpr uint32_t kBits = 19;
inline constexpr uint8_t kNew = 0xff;  // a new shape follows (varint)
inline constexpr size_t kTable = 0xff;  // shapes a trace can name by index
}  // namespace shape

// The extras' mask (after the shape, when kExtras).
namespace extra {
inline constexpr uint64_t kWraps = 1, kGap = 2, kRaw = 4, kRing = 8, kClears = 16, kBornBack = 32, kAll = 63;
}

class WorkTraceDecoder {
 public:
  explicit WorkTraceDecoder(sim::Tick quantum) : q_(quantum) { shapes_.reserve(shape::kTable); }
  // The next bytes to decode (a block's; the state carries on).
  void input(const uint8_t* p, const uint8_t* end) { p_ = p, end_ = end; }
  bool more() const { return p_ < end_; }
  const uint8_t* at() const { return p_; }
  // Decodes one record into it (it.lost points into the decoder until the
  // next call). False, with error(), if the record is not well formed.
  inline bool next(WorkItem& it);
  const char* error() const { return error_; }

 private:
  struct Shape {
    uint8_t words, column, handshake, ip;
    bool slot_bound, ring, extras, same_born, same_ip, same_out;
  };
  uint64_t varint() {
    if (p_ < end_ && *p_ < 0x80) return *p_++;  // most are one byte
    return long_varint();
  }
  uint64_t long_varint() {
    uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (p_ >= end_) return fail("cut inside a record");
      const uint8_t b = *p_++;
      v |= static_cast<uint64_t>(b & 0x7f) << shift;
      if (!(b & 0x80)) return v;
    }
    return fail("a number longer than 64 bits");
  }
  static int64_t unzigzag(uint64_t z) { return static_cast<int64_t>(z >> 1) ^ -static_cast<int64_t>(z & 1); }
  int64_t zigzag() { return unzigzag(varint()); }
  uint64_t fail(const char* why) {
    if (!error_) error_ = why;
    p_ = end_;
    return 0;
  }
  inline const Shape* read_shape();
  inline void read_lost(uint64_t index, uint64_t gap, WorkItem& it);

  const uint8_t* p_ = nullptr;
  const uint8_t* end_ = nullptr;
  const char* error_ = nullptr;
  sim::Tick q_;
  std::vector<Shape> shapes_;
  Shape new_shape_{};
  std::vector<LostEvent> lost_;
  uint64_t next_index_ = 0;
  uint64_t born_ = 0, any_born_ = 0, ip_latency_ = 0;  // ps; the latency a difference, mod 2^64
  std::array<uint64_t, 64> out_latency_{};  // the last one per IpWork flags
  uint8_t ring_ = 0;                       // the last non-empty ring's size
  std::array<std::array<uint16_t, 3>, 2> clears_{};  // the last ones without and with matching
};

// The shape of the record at p_: one of the table's, or a new one (added
// to the table while it has room).
const WorkTraceDecoder::Shape* WorkTraceDecoder::read_shape() {
  const uint8_t b = p_ < end_ ? *p_++ : (fail("cut inside a record"), 0);
  if (b != shape::kNew) {
    if (b < shapes_.size()) return &shapes_[b];
    fail("its shape is not one the trace named before");
    return nullptr;
  }
  const uint64_t v = varint();
  const unsigned words = v & shape::kWords, column = (v >> shape::kColumnShift) & 3;
  const unsigned handshake = (v >> shape::kHandshakeShift) & 3;
  if (v >> shape::kBits || words == 0 || column >= words || handshake > 2) {
    fail("a shape outside the record's fields");
    return nullptr;
  }
  const Shape s{static_cast<uint8_t>(words), static_cast<uint8_t>(column), static_cast<uint8_t>(handshake),
                static_cast<uint8_t>((v >> shape::kIpShift) & 63), (v & shape::kSlotBound) != 0,
                (v & shape::kRing) != 0, (v & shape::kExtras) != 0, (v & shape::kSameBorn) != 0,
                (v & shape::kSameIpLatency) != 0, (v & shape::kSameOutLatency) != 0};
  if (shapes_.size() < shape::kTable) shapes_.push_back(s);
  new_shape_ = s;  // (once the table is full, every further new shape is coded in full)
  return &new_shape_;
}

// The `gap` input events lost before event `index`, in index order: their
// place and handshake, their sensor time from the previous event's.
void WorkTraceDecoder::read_lost(uint64_t index, uint64_t gap, WorkItem& it) {
  // Each takes 2 bytes or more: a gap longer than the rest is not read.
  if (gap > static_cast<uint64_t>(end_ - p_) / 2) {
    fail("more events lost before it than the rest of its block can hold");
    return;
  }
  lost_.resize(gap);
  for (uint64_t k = 0; k < gap; ++k) {
    const uint64_t code = varint();
    any_born_ += static_cast<uint64_t>(zigzag()) * ((code & 8) ? 1 : sim::kPsPerUs);
    if (code >> 4 || ((code >> 1) & 3) > 2) fail("a lost event outside its fields");
    lost_[k] = {index - gap + k, any_born_, static_cast<uint8_t>((code >> 1) & 3),
                (code & 1) != 0};
  }
  it.lost = lost_.data();
  it.lost_n = static_cast<uint32_t>(gap);
}

bool WorkTraceDecoder::next(WorkItem& it) {
  const Shape* const sp = read_shape();
  if (!sp) return false;
  const Shape s = *sp;
  // Into locals first: the stores into `it` (bytes among them) could
  // alias the decoder's state, which would then be read again after each.
  uint64_t x = 0, wraps = 0, gap = 0;
  if (s.extras) {
    x = varint();
    if (x & ~extra::kAll) fail("extras outside the record's fields");
    if (x & extra::kWraps) wraps = varint();
    if (x & extra::kGap) gap = varint();
    if (x & extra::kRing) ring_ = static_cast<uint8_t>(varint());
    if (x & extra::kClears)
      for (auto& c : clears_[(s.ip >> 4) & 1]) c = static_cast<uint16_t>(varint());
  }
  // The sensor time from the previous record's; the IP input's latency
  // from the previous record's, the output's from the last of an event
  // with the same IpWork flags.
  const bool raw = x & extra::kRaw;
  const uint64_t unit = raw ? 1 : q_;
  // (In unsigned arithmetic, which wraps as two's complement: the same
  // sums for a well-formed trace, and defined ones for any other.)
  uint64_t born = born_, ip_latency = ip_latency_, out = out_latency_[s.ip];
  if (!s.same_born) {
    const uint64_t d = varint() * (raw ? 1 : sim::kPsPerUs);
    born = (x & extra::kBornBack) ? born - d : born + d;
  }
  if (!s.same_ip) ip_latency += static_cast<uint64_t>(zigzag()) * unit;
  if (!s.same_out) out += static_cast<uint64_t>(zigzag()) * unit;
  born_ = born, ip_latency_ = ip_latency, out_latency_[s.ip] = out;
  const uint64_t index = next_index_ + gap;
  next_index_ = index + 1;
  it.born = born;
  it.written = born + ip_latency + out;
  it.index = index;
  it.wraps = wraps;
  it.words = s.words, it.column = s.column, it.slot_bound = s.slot_bound, it.handshake = s.handshake;
  IpWork& ip = it.ip;
  ip.written = born + ip_latency;
  ip.pre_rotated = s.ip & 1, ip.rotated = s.ip & 2, ip.corner_checked = s.ip & 4;
  ip.corner = s.ip & 8, ip.matched = s.ip & 16, ip.skipped = s.ip & 32;
  ip.ring = s.ring ? ring_ : 0;
  ip.clears = clears_[(s.ip >> 4) & 1];
  it.lost_n = 0;
  if (gap) read_lost(index, gap, it);
  any_born_ = born_;
  return !error_;
}

}  // namespace edflow::retime
