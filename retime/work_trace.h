// The work trace of a run, from the EDFLOW IP's input FIFO on (issue 22):
// per event leaving the IP, what the timing of the IP and of the back end
// needs that the rest of the platform decided: when the DAVIS controller
// wrote it into top.edflow.ip_input, what each IP PE's cost formula reads
// of it (IpWork), when the IP wrote it into top.edflow.abmof_output, when
// it left the sensor, and the words the output packer makes of it (their
// number, the column word's place, full wrap words). The re-timers
// (back_end_retimer.h, chain_retimer.h) replay it for other timing
// parameters without SystemC.
//
// File: one line "edflow-vp work trace 3", one line of JSON (the key: the
// input, the replay window and scale, the recorded effective parameters
// and their hash), the records, the footer JSON (what the recorded run
// measured elsewhere) and its length as 8 bytes little endian. Written to
// a temporary file and renamed when complete (common/output_file.h).
//
// A record: a flag byte (bits 0-2 words, 3-4 column word, 5 extras
// follow, 6 slot-bound: the recorded write time equalled the time its slot
// was freed, 7 raw: times in ps), then the extras (a varint mask: 1 the
// wrap count follows, 2 the gap in input event indices, both varints;
// rare: a long silence, events lost before the IP), the write time's delta
// from the previous record's (varint, in quanta of the key's
// time_quantum_ps unless raw) and a varint holding the sensor time's
// delta (zigzag, in us unless raw) shifted left by 2 over the event's AER
// handshake (platforms/davis346zynq/pl/aer_handshake.h; version 3). Then
// the IP's part: a flag byte (IpWork's bits 0-5, 6 the ring is not empty:
// its size is the last non-empty one's, 7 extras follow), the extras (a
// varint mask: 1 a new ring size, 2 the words cleared per scale (three
// varints; else the previous event's), 4 the IP input time is raw), and
// the IP input write time's delta (varint, in quanta unless raw). Then,
// after a gap in input indices (version 3), per event lost in it (in
// index order) a varint (bit 0 lost at the sensor, bits 1-2 its
// handshake) and its sensor time's delta from the previous event's, lost
// or not (zigzag varint, ps). Events lost after the last record are in the
// footer ("lost_after": [index, sensor time ps, handshake, at sensor]).
// Versions 1 and 2 are refused by name.
#pragma once
#include <algorithm>
#include <array>
#include <deque>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/tick.h"

namespace edflow::output {
class OutputFile;
}

namespace edflow::retime {

inline constexpr const char* kTraceMagic = "edflow-vp work trace 3";

// What the EDFLOW IP's PEs' cost formulas read of an event (sfast_cost.h,
// abmof_cost.h) and the decisions the IP took on it, as the packer finds
// them in its token.
struct IpWork {
  sim::Tick written = 0;        // into top.edflow.ip_input by the DAVIS controller
  bool pre_rotated = false;     // SFAST's rotation (preProcessStream)
  bool rotated = false;         // ABMOF's rotation (SliceRotator)
  bool corner_checked = false;  // finalCornerChecking's corner flag
  bool corner = false;          // the final one (combineOutputStream)
  bool matched = false;         // ABMOF's matching PEs ran for it
  bool skipped = false;         // DVSInterface skipped its flow (half full)
  uint8_t ring = 0;             // SFAST's outer ring size (0: a border event)
  std::array<uint16_t, 3> clears{};  // RWSlices' words cleared, per scale
};

// An input event that did not reach the IP: lost at the sensor (the AER
// backlog full) or skipped by the DVS state machine (the DVS FIFO full).
struct LostEvent {
  uint64_t index = 0;
  sim::Tick born = 0;
  uint8_t handshake = 0;  // the DVS state machine's (none at the sensor: 0)
  bool at_sensor = false;
};

struct WorkItem {
  sim::Tick written = 0;  // into the IP's output FIFO
  sim::Tick born = 0;     // left the sensor (the packer's latency and the host's)
  uint64_t index = 0;     // the input event's index (as the report counts drops)
  uint64_t wraps = 0;     // full wrap words before the event's words
  uint8_t words = 0;      // the event's words (1-7)
  uint8_t column = 0;     // index of its column word among them (0-3)
  bool slot_bound = false;
  uint8_t handshake = 0;  // AerHandshake of the DVS state machine
  IpWork ip;
  // The input events lost just before this one (index - lost .. index - 1).
  const LostEvent* lost = nullptr;
  uint32_t lost_n = 0;
};

class WorkTraceWriter {
 public:
  // key: the header JSON; out_depth and free_latency: the IP output FIFO's
  // as recorded (for the slot-bound flag), quantum: write times' unit.
  WorkTraceWriter(const std::string& path, const nlohmann::json& key, size_t out_depth,
                  sim::Tick free_latency, sim::Tick quantum);
  ~WorkTraceWriter();
  // Item n of the IP output FIFO: written at w, read at r by the packer.
  void add(sim::Tick w, sim::Tick r, sim::Tick born, uint64_t index, uint64_t wraps, unsigned words,
           unsigned column, const IpWork& ip = {});
  // The front end, before the event reaches add(): the DVS state machine
  // accepted event `index` with this handshake (dropped: the DVS FIFO was
  // full); the sensor lost event `index` (its AER backlog full).
  void note_handshake(uint64_t index, sim::Tick born, uint8_t handshake, bool dropped);
  void note_sensor_loss(uint64_t index, sim::Tick born);
  // Writes the footer and puts the file in place.
  void finish(const nlohmann::json& footer);
  uint64_t events() const { return n_; }
  uint64_t record_bytes() const { return bytes_; }

 private:
  void flush();
  void add_ip(const IpWork& ip);
  uint8_t add_lost(uint64_t index, uint64_t gap);  // the lost events before index; index's handshake
  LostEvent next_lost();
  struct Handshake {
    uint64_t index;
    sim::Tick born;
    uint8_t handshake;
    bool dropped;
  };
  std::deque<Handshake> handshakes_;
  std::deque<LostEvent> sensor_lost_;
  std::vector<uint8_t> lost_buf_;  // the record's lost events, written after its IP part
  sim::Tick last_any_born_ = 0;
  std::unique_ptr<output::OutputFile> file_;
  std::vector<uint8_t> buf_;
  std::vector<sim::Tick> reads_;  // the last out_depth read times, ring
  sim::Tick free_latency_, quantum_;
  sim::Tick last_w_ = 0, last_born_ = 0, last_ip_ = 0;
  uint8_t last_ring_ = 0;
  std::array<uint16_t, 3> last_clears_{};
  uint64_t next_index_ = 0;  // the index that needs no gap
  uint64_t n_ = 0, bytes_ = 0;
};

// A trace read whole (records stay encoded; for_each decodes them).
class WorkTrace {
 public:
  // Throws std::runtime_error naming the file and what is wrong with it.
  static WorkTrace load(const std::string& path);
  const nlohmann::json& key() const { return key_; }
  const nlohmann::json& footer() const { return footer_; }
  uint64_t events() const { return footer_.value("events", uint64_t{0}); }
  size_t record_bytes() const { return records_.size(); }
  // The events lost after the last record (the footer's lost_after).
  const std::vector<LostEvent>& lost_after() const { return lost_after_; }
  const std::string& path() const { return path_; }

  // f(const WorkItem&) for every record in order.
  template <class F>
  void for_each(F&& f) const {
    const uint8_t* p = records_.data();
    const uint8_t* const end = p + records_.size();
    WorkItem it;
    const sim::Tick q = quantum_;
    uint64_t next_index = 0;
    uint8_t last_ring = 0;  // the last non-empty ring's size
    std::vector<LostEvent> lost;
    sim::Tick any_born = 0;  // the last sensor time, lost or not
    while (p < end) {
      const uint8_t flags = *p++;
      it.words = flags & 7;
      it.column = (flags >> 3) & 3;
      const uint64_t extras = (flags & 0x20) ? varint(p, end) : 0;
      it.wraps = (extras & 1) ? varint(p, end) : 0;
      const uint64_t gap = (extras & 2) ? varint(p, end) : 0;
      it.index = next_index + gap;
      next_index = it.index + 1;
      it.slot_bound = flags & 0x40;
      const bool raw = flags & 0x80;
      it.written += varint(p, end) * (raw ? 1 : q);
      const uint64_t zh = varint(p, end);
      it.handshake = static_cast<uint8_t>(zh & 3);
      const uint64_t z = zh >> 2;
      const int64_t d = static_cast<int64_t>(z >> 1) ^ -static_cast<int64_t>(z & 1);
      it.born += static_cast<sim::Tick>(d) * (raw ? 1 : sim::kPsPerUs);
      decode_ip(p, end, it.ip, q, last_ring);
      it.lost_n = 0;
      if (gap) {
        // Each lost event takes 2 bytes or more: a corrupt gap stays in bounds.
        const uint64_t n = std::min<uint64_t>(gap, static_cast<uint64_t>(end - p) / 2);
        lost.resize(n);
        it.lost_n = static_cast<uint32_t>(n);
        for (uint64_t k = 0; k < n; ++k) {
          const uint64_t code = varint(p, end), zb = varint(p, end);
          any_born += static_cast<sim::Tick>(static_cast<int64_t>(zb >> 1) ^ -static_cast<int64_t>(zb & 1));
          lost[k] = {it.index - gap + k, any_born, static_cast<uint8_t>((code >> 1) & 3), static_cast<bool>(code & 1)};
        }
        it.lost = lost.data();
      }
      any_born = it.born;
      f(static_cast<const WorkItem&>(it));
    }
  }

 private:
  static uint64_t varint(const uint8_t*& p, const uint8_t* end) {
    uint64_t v = 0;
    for (int shift = 0; p < end && shift < 64; shift += 7) {
      const uint8_t b = *p++;
      v |= static_cast<uint64_t>(b & 0x7f) << shift;
      if (!(b & 0x80)) return v;
    }
    return v;  // a cut record: load() checked the count, for_each stays in bounds
  }
  static void decode_ip(const uint8_t*& p, const uint8_t* end, IpWork& ip, sim::Tick q, uint8_t& last_ring) {
    const uint8_t b = p < end ? *p++ : 0;
    ip.pre_rotated = b & 1;
    ip.rotated = b & 2;
    ip.corner_checked = b & 4;
    ip.corner = b & 8;
    ip.matched = b & 16;
    ip.skipped = b & 32;
    const uint64_t extras = (b & 0x80) ? varint(p, end) : 0;
    if (extras & 1) last_ring = static_cast<uint8_t>(varint(p, end));
    if (extras & 2)
      for (auto& c : ip.clears) c = static_cast<uint16_t>(varint(p, end));
    ip.written += varint(p, end) * ((extras & 4) ? 1 : q);
    ip.ring = (b & 0x40) ? last_ring : 0;
  }
  std::string path_;
  nlohmann::json key_, footer_;
  std::vector<uint8_t> records_;
  std::vector<LostEvent> lost_after_;
  sim::Tick quantum_ = 1;
};

}  // namespace edflow::retime
