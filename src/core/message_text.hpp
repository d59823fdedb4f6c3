// Text from files and users inside messages: bounded and printable. A hostile scene may hold a
// 20 MB key, a terminal escape sequence or bytes that are not UTF-8; none of that may reach a
// terminal or the status bar as it is.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace mp {

inline constexpr std::size_t max_quoted_chars = 80;

// Control characters (below U+0020, and DEL) as \n, \t or \u001b, bytes that are not UTF-8 as
// \xff; everything else unchanged. Never throws.
std::string printable_text(std::string_view text);

// `text` in double quotes for a message: printable_text() of at most `max_chars` bytes (never a
// UTF-8 sequence cut in half); a longer one ends with an ellipsis and its length:
// "abc..." (20000000 bytes).
std::string quoted_text(std::string_view text, std::size_t max_chars = max_quoted_chars);

} // namespace mp
