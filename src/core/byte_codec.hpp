// core/byte_codec.hpp — little-endian encoding of numbers, strings and vectors into a byte
// string (or streamed in chunks to a sink, e.g. a file), and a bounds-checked decoder that
// never reads past its input and never allocates more than the input could hold (every count
// is checked against the bytes left first).
// Used by the checkpoint format (run/checkpoint.cpp) and the engine state
// (engine/engine_state.cpp).
#pragma once
#include <bit>
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace grangas::codec {

// Thrown on truncated or malformed input; the message says which field.
struct DecodeError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

inline uint64_t to_le(uint64_t v) {
  if constexpr (std::endian::native == std::endian::big) return __builtin_bswap64(v);
  return v;
}

class Writer {
 public:
  // In memory: bytes() holds everything written.
  Writer() = default;
  // Streaming: whenever `chunk` bytes are buffered they are passed to `sink` and dropped, so an
  // encoding of any size (a checkpoint at N = 10^7 is 1.6 GB) holds at most about one chunk;
  // flush() passes on the rest. bytes() then holds only what is not yet flushed.
  using Sink = std::function<void(std::string_view)>;
  Writer(Sink sink, size_t chunk) : sink_(std::move(sink)), chunk_(chunk) { out_.reserve(chunk); }
  void u32(uint32_t v) { u64_bytes(v, 4); }
  void u64(uint64_t v) { u64_bytes(v, 8); }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  void boolean(bool b) { u32(b ? 1 : 0); }
  void str(std::string_view s) {
    u64(s.size());
    if (sink_ && out_.size() + s.size() > chunk_) {  // large strings go to the sink as they are
      flush();
      sink_(s);
      flushed_ += s.size();
      return;
    }
    out_.append(s);
    spill();
  }
  void f64s(const std::vector<double>& v) {
    u64(v.size());
    for (double x : v) f64(x);
  }
  std::string& bytes() { return out_; }
  // Large payloads (engine states, checkpoints: ~100 bytes per particle) are reserved once:
  // growing by doubling would hold up to twice the bytes, and three times while it copies.
  void reserve(size_t n) { out_.reserve(n); }
  // Bytes written so far, flushed or not.
  uint64_t written() const { return flushed_ + out_.size(); }
  void flush() {
    if (!sink_ || out_.empty()) return;
    sink_(out_);
    flushed_ += out_.size();
    out_.clear();
  }

 private:
  void u64_bytes(uint64_t v, int n) {
    const uint64_t le = to_le(v);
    char b[8];
    std::memcpy(b, &le, 8);
    out_.append(b, n);  // little-endian: the low bytes come first
    spill();
  }
  void spill() {
    if (sink_ && out_.size() >= chunk_) flush();
  }
  std::string out_;
  Sink sink_;
  size_t chunk_ = 0;
  uint64_t flushed_ = 0;
};

// Counts the bytes a Writer would write, without writing them: a length prefix computed from
// the very code that writes the payload (Engine::state_bytes), so the two cannot disagree.
class Counter {
 public:
  void u32(uint32_t) { n_ += 4; }
  void u64(uint64_t) { n_ += 8; }
  void i32(int32_t) { n_ += 4; }
  void f64(double) { n_ += 8; }
  void boolean(bool) { n_ += 4; }
  void f64s(const std::vector<double>& v) { n_ += 8 + 8 * uint64_t(v.size()); }
  uint64_t written() const { return n_; }

 private:
  uint64_t n_ = 0;
};

class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  uint32_t u32(const char* what) { return uint32_t(uint_bytes(4, what)); }
  uint64_t u64(const char* what) { return uint_bytes(8, what); }
  int32_t i32(const char* what) { return static_cast<int32_t>(u32(what)); }
  double f64(const char* what) { return std::bit_cast<double>(u64(what)); }
  bool boolean(const char* what) {
    const uint32_t v = u32(what);
    if (v > 1) throw DecodeError(std::string(what) + ": not a boolean");
    return v == 1;
  }
  // A length-prefixed string of at most max_len bytes.
  std::string str(const char* what, uint64_t max_len) {
    const uint64_t n = count(what, 1, max_len);
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  // A count of items of `item_bytes` each: at most `max_items` and what the input still holds.
  uint64_t count(const char* what, uint64_t item_bytes, uint64_t max_items) {
    const uint64_t n = u64(what);
    if (n > max_items || n > left() / item_bytes)
      throw DecodeError(std::string(what) + ": count beyond the limit or the end of the data");
    return n;
  }
  std::vector<double> f64s(const char* what, uint64_t max_items) {
    std::vector<double> v(count(what, 8, max_items));
    for (double& x : v) x = f64(what);
    return v;
  }
  uint64_t left() const { return in_.size() - pos_; }

 private:
  uint64_t uint_bytes(int n, const char* what) {
    if (left() < uint64_t(n)) throw DecodeError(std::string(what) + ": truncated");
    uint64_t v = 0;
    for (int i = 0; i < n; ++i) v |= uint64_t(static_cast<unsigned char>(in_[pos_ + i])) << (8 * i);
    pos_ += n;
    return v;
  }
  std::string_view in_;
  uint64_t pos_ = 0;
};

// FNV-1a, 64 bit: the checksum of a checkpoint's payload, also fed piece by piece (a
// streamed checkpoint): the hash of the concatenation, whatever the pieces.
class Fnv1a64 {
 public:
  void add(std::string_view data) {
    for (char c : data) {
      h_ ^= static_cast<unsigned char>(c);
      h_ *= 0x100000001b3ull;
    }
  }
  uint64_t value() const { return h_; }

 private:
  uint64_t h_ = 0xcbf29ce484222325ull;
};

inline uint64_t fnv1a64(std::string_view data) {
  Fnv1a64 h;
  h.add(data);
  return h.value();
}

}  // namespace grangas::codec
