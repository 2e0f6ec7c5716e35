// io/error_text.hpp — how an error line quotes what the user gave (a config value, a key, a path,
// a command-line argument, a line of an input file): on one line and at most kMaxQuoted
// characters, so a 10 kB value gives a readable one-line error (one line, as the CLI promises).
#pragma once
#include <cstddef>
#include <string>
#include <string_view>

namespace grangas {

inline constexpr std::size_t kMaxQuoted = 80;

// `text` with control characters (newlines, tabs, ...) turned into spaces; longer than
// kMaxQuoted, its head and tail around "..." (the tail keeps a path's file name), cut between
// UTF-8 characters. The result is at most kMaxQuoted bytes.
std::string quote_value(std::string_view text);

}  // namespace grangas
