#include "io/decompress.h"

#include <lz4frame.h>
#include <zstd.h>

#include <stdexcept>
#include <string>

namespace edflow::io {

Decompressor::Decompressor(Codec codec) : codec_(codec), out_(size_t{1} << 16) {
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
}

void Decompressor::grow(size_t max_out) {
  if (out_.size() >= max_out)
    throw std::runtime_error("decompressed packet is larger than " + std::to_string(max_out) + " bytes");
  out_.resize(std::min(max_out, out_.size() * 2));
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
  size_t in_pos = 0, out_pos = 0;
  for (;;) {
    if (out_pos == out_.size()) grow(max_out);
    size_t src = in.size() - in_pos, dst = out_.size() - out_pos;
    size_t hint = LZ4F_decompress(ctx, out_.data() + out_pos, &dst, in.data() + in_pos, &src, nullptr);
    if (LZ4F_isError(hint))
      throw std::runtime_error(std::string("corrupt LZ4 data: ") + LZ4F_getErrorName(hint));
    in_pos += src;
    out_pos += dst;
    if (hint == 0) break;  // frame complete
    if (in_pos == in.size() && dst == 0) throw std::runtime_error("truncated LZ4 frame");
  }
  if (in_pos != in.size()) throw std::runtime_error("bytes after the end of the LZ4 frame");
  return {out_.data(), out_pos};
}

std::span<const uint8_t> Decompressor::run_zstd(std::span<const uint8_t> in, size_t max_out) {
  auto* ctx = static_cast<ZSTD_DStream*>(zstd_);
  ZSTD_DCtx_reset(ctx, ZSTD_reset_session_only);
  ZSTD_inBuffer src{in.data(), in.size(), 0};
  size_t out_pos = 0;
  for (;;) {
    if (out_pos == out_.size()) grow(max_out);
    ZSTD_outBuffer dst{out_.data(), out_.size(), out_pos};
    size_t hint = ZSTD_decompressStream(ctx, &dst, &src);
    if (ZSTD_isError(hint))
      throw std::runtime_error(std::string("corrupt zstd data: ") + ZSTD_getErrorName(hint));
    bool progressed = dst.pos > out_pos;
    out_pos = dst.pos;
    if (hint == 0) break;  // frame complete
    if (src.pos == src.size && !progressed && out_pos < out_.size())
      throw std::runtime_error("truncated zstd frame");
  }
  if (src.pos != src.size) throw std::runtime_error("bytes after the end of the zstd frame");
  return {out_.data(), out_pos};
}

}  // namespace edflow::io
