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
// File: one line "edflow-vp work trace 4", one line of JSON (the key: the
// input, the replay window and scale, the recorded effective parameters
// and their hash), the blocks of records, the footer JSON (what the
// recorded run measured elsewhere, the events and the blocks' bytes) and
// its length as 8 bytes little endian. Written to a temporary file and
// renamed when complete (common/output_file.h). A block: its payload's
// bytes, its records and the payload's CRC-32 (zlib's), 4 bytes little
// endian each, then the payload, whole records of about 64 KB; the
// predictions below carry on from block to block.
//
// A record (version 4) codes what the previous records predict: a shape
// byte, an index into the shapes the trace named so far (0xff: a new
// shape, a varint of work_trace_decoder.h's shape bits, named by the next
// index while there are fewer than 255). A shape holds the words (bits
// 0-2), the column word's place (3-4), slot-bound (5: the recorded write
// time equalled the time its slot was freed), the AER handshake (6-7,
// platforms/davis346zynq/pl/aer_handshake.h), IpWork's six flags (8-13),
// the ring is not empty (14: its size is the last non-empty one's),
// extras follow (15), and three "as predicted" bits whose delta is left
// out (16 the sensor time, 17 the IP input latency, 18 the output
// latency). Then the extras, a varint mask: 1 the wrap count, 2 the gap
// in input event indices (events lost before the IP), 8 a new ring size,
// 16 the words cleared per scale (three varints; else the last ones of an
// event with the same matched flag), each a varint in that order; 4 raw:
// every time below in ps; 32 the sensor time went back. Then the sensor
// time's delta from the previous record's (varint, us unless raw); the IP
// input latency's (the write into top.edflow.ip_input less the sensor
// time) delta from the previous record's, and the output latency's (the
// write into top.edflow.abmof_output less the IP input write) delta from
// the last one of an event with the same IpWork flags (zigzag varints, in
// quanta of the key's time_quantum_ps unless raw). Then, after a gap, per
// event lost in it (in index order) a varint (bit 0 lost at the sensor,
// bits 1-2 its handshake, 3 raw) and its sensor time's delta from the
// previous event's, lost or not (zigzag varint, us unless raw). Events
// lost after the last record are in the footer ("lost_after": [index,
// sensor time ps, handshake, at sensor]). Versions 1, 2 and 3 are refused
// by name.
#pragma once
#include <array>
#include <cstdint>
#include <deque>
#include <iosfwd>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "retime/work_item.h"
#include "retime/work_trace_decoder.h"
#include "sim/tick.h"

namespace edflow::output {
class OutputFile;
}

namespace edflow::retime {

inline constexpr const char* kTraceMagic = "edflow-vp work trace 4";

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
  // The blocks' bytes so far (headers included; a block is written when
  // its records reach 64 KB, and by finish()).
  uint64_t record_bytes() const { return bytes_; }

 private:
  struct Record;  // one event's fields as add() codes them (work_trace.cpp)
  void flush();
  void put_record(const Record& r);
  uint32_t shape_of(const Record& r, uint64_t& extras) const;
  void put_shape(uint32_t shape);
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
  std::vector<uint8_t> lost_buf_;  // the record's lost events, written after it
  std::unique_ptr<output::OutputFile> file_;
  std::vector<uint8_t> buf_;      // the block's records
  uint32_t block_records_ = 0;
  std::vector<sim::Tick> reads_;  // the last out_depth read times, ring
  sim::Tick free_latency_, quantum_;
  sim::Tick last_w_ = 0, last_ip_ = 0;  // for the checks: times only go forward
  // What the decoder predicts from (work_trace_decoder.h), kept alike.
  std::unordered_map<uint32_t, uint8_t> shapes_;  // shape -> its index
  int64_t last_born_ = 0, last_any_born_ = 0, ip_latency_ = 0;
  std::array<int64_t, 64> out_latency_{};
  uint8_t last_ring_ = 0;
  std::array<std::array<uint16_t, 3>, 2> last_clears_{};
  uint64_t next_index_ = 0;  // the index that needs no gap
  uint64_t n_ = 0, bytes_ = 0;
};

// A trace read whole: the blocks' payloads, checked and kept encoded
// (for_each decodes them).
class WorkTrace {
 public:
  // Throws std::runtime_error naming the file and what is wrong with it
  // (for a record or block, which one and where).
  static WorkTrace load(const std::string& path);
  const nlohmann::json& key() const { return key_; }
  const nlohmann::json& footer() const { return footer_; }
  uint64_t events() const { return footer_.value("events", uint64_t{0}); }
  // The blocks' bytes in the file (what the trace costs per event).
  uint64_t record_bytes() const { return footer_.value("record_bytes", uint64_t{0}); }
  // The events lost after the last record (the footer's lost_after).
  const std::vector<LostEvent>& lost_after() const { return lost_after_; }
  const std::string& path() const { return path_; }

  // f(const WorkItem&) for every record in order.
  template <class F>
  void for_each(F&& f) const {
    WorkTraceDecoder d(quantum_);
    d.input(records_.data(), records_.data() + records_.size());
    WorkItem it;
    while (d.more() && d.next(it)) f(static_cast<const WorkItem&>(it));  // load() checked every record
  }

 private:
  void read_blocks(std::istream& in, uint64_t from, uint64_t to);
  std::string path_;
  nlohmann::json key_, footer_;
  std::vector<uint8_t> records_;  // the payloads, one after the other
  std::vector<LostEvent> lost_after_;
  sim::Tick quantum_ = 1;
};

}  // namespace edflow::retime
