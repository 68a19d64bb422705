#pragma once
// TOML text made safe for the toml++ that rubble links (Debian 12's 3.3) before it is parsed.
//
// Fuzzing found that toml++ 3.3 reaches undefined behaviour on malformed text: its lookup of
// non-ASCII whitespace hits an "unreachable" for the code points U+00A1-U+0499 and U+FC06-U+FEFE
// (upstream marzer/tomlplusplus#295, #190) whenever its scanner meets one outside a string — after
// a glued quote, an unknown escape, a stray '=' — and its table-header parser asserts on headers
// that do not start with a key (#294, #301). Refusing every malformed shape that leads there is a
// race against the fuzzer; instead the text toml++ sees is pure ASCII, which never reaches that
// lookup: a character outside ASCII in a string is written as its \u escape (a literal string
// holding one becomes the equal basic string), one in a comment as '?'. The document means the
// same; lines stay where they were, so toml++'s line numbers still name the file's lines.

#include <string>
#include <string_view>

#include "sim/result.h"

namespace rubble::sim {

/// The same TOML document in ASCII only, or "source:line: not valid TOML: …" for text that TOML
/// 1.0 forbids anyway and that the conversion or toml++ cannot take: a control character (all but
/// tab, CR, LF), bytes that are not UTF-8, a character outside ASCII outside strings and comments,
/// a string glued to a value, an unknown escape, a table header that does not start with a key.
/// A UTF-8 byte-order mark at the start is dropped.
Result<std::string> asciiToml(std::string_view text, std::string_view source);

}  // namespace rubble::sim
