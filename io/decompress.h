// Whole-frame decompression of one AEDAT 4.0 packet body with liblz4 (frame
// format) or libzstd. Keeps its context and output buffer between packets,
// so memory is bounded by the largest packet, not the file.
#pragma once
#include <cstdint>
#include <span>

namespace edflow::io {

enum class Codec { None, Lz4, Zstd };

class Decompressor {
 public:
  explicit Decompressor(Codec codec);
  ~Decompressor();
  Decompressor(const Decompressor&) = delete;
  Decompressor& operator=(const Decompressor&) = delete;

  // Decompresses exactly one complete frame. Throws std::runtime_error with
  // the library's reason for corrupt or truncated data, or for output larger
  // than max_out bytes (a lying or hostile header must not exhaust memory).
  std::span<const uint8_t> run(std::span<const uint8_t> in, size_t max_out);
  Codec codec() const { return codec_; }
  // Bytes the output buffer holds now (what the largest frame so far cost).
  size_t buffer_bytes() const { return out_size_; }

 private:
  std::span<const uint8_t> run_lz4(std::span<const uint8_t> in, size_t max_out);
  std::span<const uint8_t> run_zstd(std::span<const uint8_t> in, size_t max_out);
  void grow(size_t limit);
  void reserve_declared(uint64_t declared);
  void resize(size_t bytes);

  Codec codec_;
  void* lz4_ = nullptr;   // LZ4F_dctx*
  void* zstd_ = nullptr;  // ZSTD_DStream*
  // malloc'd, not a vector: realloc moves a large block by remapping its
  // pages (no old + new copy at the peak) and leaves new pages untouched
  // until the frame writes them.
  uint8_t* out_ = nullptr;
  size_t out_size_ = 0;
};

}  // namespace edflow::io
