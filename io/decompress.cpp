#include "io/decompress.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace edflow::io {

Decompressor::Decompressor(Codec codec) : codec_(codec) {
  resize(size_t{1} << 16);
  if (codec_ == Codec::Lz4) {
    LZ4F_dctx* ctx = nullptr;
    if (LZ4F_isError(LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION)))
      throw std::runtime_error("cannot create an LZ4 context");
    lz4_ = ctx;
  } else if (codec_ == Codec::Zstd) {
    zstd_ = ZSTD_createDStream();
    if (!zstd_) throw std::runtime_error("cannot create a zstd context");
  }
}

Decompressor::~Decompressor() {
  if (lz4_) LZ4F_freeDecompressionContext(static_cast<LZ4F_dctx*>(lz4_));
  if (zstd_) ZSTD_freeDStream(static_cast<ZSTD_DStream*>(zstd_));
  std::free(out_);
}

void Decompressor::resize(size_t bytes) {
  auto* p = static_cast<uint8_t*>(std::realloc(out_, bytes));
  if (!p) throw std::runtime_error("out of memory for a " + std::to_string(bytes) + "-byte packet");
  out_ = p;
  out_size_ = bytes;
}

namespace {

// The most output one input byte can give: an LZ4 match-length byte adds 255
// bytes; a 4-byte zstd RLE block fills a whole 128 KiB block. A frame
// cannot decompress to more than this, whatever it claims, so the buffer
// never grows past it (plus one block of slack).
constexpr size_t kLz4MaxRatio = 255, kZstdMaxRatio = (size_t{128} << 10) / 4;
constexpr size_t kSlack = size_t{128} << 10;

size_t output_limit(size_t in_bytes, size_t ratio, size_t max_out) {
  return in_bytes > (max_out - kSlack) / ratio ? max_out : std::min(max_out, in_bytes * ratio + kSlack);
}

std::runtime_error too_large(const char* codec, uint64_t declared, size_t max_out) {
  return std::runtime_error(std::string(codec) + " frame declares " + std::to_string(declared) +
                            " decompressed bytes, more than the " + std::to_string(max_out) +
                            " a packet may have");
}

}  // namespace

void Decompressor::grow(size_t limit) {
  if (out_size_ >= limit)
    throw std::runtime_error("decompressed packet is larger than " + std::to_string(limit) +
                             " bytes (the most its compressed size or the packet cap allows)");
  resize(std::min(limit, out_size_ * 2));
}

void Decompressor::reserve_declared(uint64_t declared) {
  if (declared <= out_size_) return;
  // The old content is not needed: free it before taking the new block.
  std::free(out_);
  out_ = nullptr;
  out_size_ = 0;
  resize(static_cast<size_t>(declared));
}

std::span<const uint8_t> Decompressor::run(std::span<const uint8_t> in, size_t max_out) {
  switch (codec_) {
    case Codec::None:
      return in;
    case Codec::Lz4:
      return run_lz4(in, max_out);
    case Codec::Zstd:
      return run_zstd(in, max_out);
  }
  return {};
}

std::span<const uint8_t> Decompressor::run_lz4(std::span<const uint8_t> in, size_t max_out) {
  auto* ctx = static_cast<LZ4F_dctx*>(lz4_);
  LZ4F_resetDecompressionContext(ctx);
  // The frame header first: its content size, when given, is checked
  // before a byte of output is allocated.
  LZ4F_frameInfo_t frame{};
  size_t in_pos = in.size(), out_pos = 0;
  const size_t header = LZ4F_getFrameInfo(ctx, &frame, in.data(), &in_pos);
  if (LZ4F_isError(header))
    throw std::runtime_error(std::string("corrupt LZ4 data: ") + LZ4F_getErrorName(header));
  if (frame.contentSize > max_out) throw too_large("LZ4", frame.contentSize, max_out);
  if (frame.contentSize) reserve_declared(frame.contentSize);
  const size_t limit = frame.contentSize ? out_size_ : output_limit(in.size(), kLz4MaxRatio, max_out);
  for (;;) {
    if (out_pos == out_size_) grow(limit);
    size_t src = in.size() - in_pos, dst = out_size_ - out_pos;
    size_t hint = LZ4F_decompress(ctx, out_ + out_pos, &dst, in.data() + in_pos, &src, nullptr);
    if (LZ4F_isError(hint))
      throw std::runtime_error(std::string("corrupt LZ4 data: ") + LZ4F_getErrorName(hint));
    in_pos += src;
    out_pos += dst;
    if (hint == 0) break;  // frame complete
    if (in_pos == in.size() && dst == 0) throw std::runtime_error("truncated LZ4 frame");
  }
  if (in_pos != in.size()) throw std::runtime_error("bytes after the end of the LZ4 frame");
  return {out_, out_pos};
}

std::span<const uint8_t> Decompressor::run_zstd(std::span<const uint8_t> in, size_t max_out) {
  auto* ctx = static_cast<ZSTD_DStream*>(zstd_);
  ZSTD_DCtx_reset(ctx, ZSTD_reset_session_only);
  ZSTD_inBuffer src{in.data(), in.size(), 0};
  // A declared content size is checked before a byte of output is allocated.
  const unsigned long long declared = ZSTD_getFrameContentSize(in.data(), in.size());
  if (declared == ZSTD_CONTENTSIZE_ERROR) throw std::runtime_error("corrupt zstd data: no zstd frame header");
  const bool known = declared != ZSTD_CONTENTSIZE_UNKNOWN;
  if (known && declared > max_out) throw too_large("zstd", declared, max_out);
  if (known) reserve_declared(declared);
  const size_t limit =
      known ? std::max<size_t>(out_size_, 1) : output_limit(in.size(), kZstdMaxRatio, max_out);
  size_t out_pos = 0;
  for (;;) {
    if (out_pos == out_size_) grow(limit);
    ZSTD_outBuffer dst{out_, out_size_, out_pos};
    size_t hint = ZSTD_decompressStream(ctx, &dst, &src);
    if (ZSTD_isError(hint))
      throw std::runtime_error(std::string("corrupt zstd data: ") + ZSTD_getErrorName(hint));
    bool progressed = dst.pos > out_pos;
    out_pos = dst.pos;
    if (hint == 0) break;  // frame complete
    if (src.pos == src.size && !progressed && out_pos < out_size_)
      throw std::runtime_error("truncated zstd frame");
  }
  if (src.pos != src.size) throw std::runtime_error("bytes after the end of the zstd frame");
  return {out_, out_pos};
}

}  // namespace edflow::io
