// io/error_text.cpp — one-line, length-capped quotes of user input in error lines (error_text.hpp).
#include "io/error_text.hpp"

namespace grangas {

namespace {

bool continuation(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

}  // namespace

std::string quote_value(std::string_view text) {
  std::string out(text);
  if (out.size() > kMaxQuoted) {
    constexpr std::size_t kTail = 27, kHead = kMaxQuoted - kTail - 3;
    std::size_t head = kHead, tail = out.size() - kTail;
    while (head > 0 && continuation(out[head])) --head;  // never split a UTF-8 character
    while (tail < out.size() && continuation(out[tail])) ++tail;
    out = out.substr(0, head) + "..." + out.substr(tail);
  }
  for (char& c : out) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) c = ' ';
  }
  return out;
}

}  // namespace grangas
