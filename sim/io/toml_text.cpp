#include "sim/io/toml_text.h"

#include <cctype>
#include <cstdint>
#include <cstdio>

namespace rubble::sim {
namespace {

// One UTF-8 sequence at s[i] (RFC 3629: no overlong forms, no surrogates, at most U+10FFFF):
// its code point and length, or length 0 when the bytes are not UTF-8.
struct CodePoint {
  std::uint32_t value = 0;
  std::size_t length = 0;
};
CodePoint decodeUtf8(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) {
    return i + k < s.size() ? static_cast<unsigned char>(s[i + k]) : 0u;
  };
  const unsigned lead = byte(0);
  std::size_t n = 0;
  std::uint32_t v = 0, min = 0;
  if (lead >= 0xc2 && lead <= 0xdf) {
    n = 2, v = lead & 0x1f, min = 0x80;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    n = 3, v = lead & 0x0f, min = 0x800;
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    n = 4, v = lead & 0x07, min = 0x10000;
  } else {
    return {};
  }
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(k) & 0xc0) != 0x80) return {};
    v = (v << 6) | (byte(k) & 0x3f);
  }
  if (v < min || v > 0x10ffff || (v >= 0xd800 && v <= 0xdfff)) return {};
  return {v, n};
}

// TOML's escape of a code point outside ASCII: \uXXXX, or \UXXXXXXXX above the BMP.
std::string escaped(std::uint32_t v) {
  char buf[16];
  if (v <= 0xffff)
    std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(v));
  else
    std::snprintf(buf, sizeof buf, "\\U%08X", static_cast<unsigned>(v));
  return buf;
}

class Converter {
 public:
  Converter(std::string_view text, std::string_view source) : t_(text), source_(source) {}

  Result<std::string> run() {
    std::size_t i = 0;
    if (t_.substr(0, 3) == "\xef\xbb\xbf") i = 3;  // a byte-order mark: TOML allows it first
    for (; i < t_.size(); ++i) {
      const char c = t_[i];
      const auto u = static_cast<unsigned char>(c);
      // TOML 1.0 allows no control character but tab anywhere, not even in strings or comments
      // (a NUL before a BOM in a literal string took toml++ to undefined behaviour: seed
      // regress-nul-bom).
      if ((u < 0x20 && c != '\t' && c != '\n' && c != '\r') || u == 0x7f) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "0x%02x", u);
        return bad(std::string("a control character (byte ") + hex + ")");
      }
      if (c == '\n') {
        if (in_ == In::Literal) return bad("a literal string not closed on its line");
        ++line_;
        if (in_ == In::Text || in_ == In::Comment || in_ == In::Basic) {
          in_ = In::Text;
          lineStart_ = true;
        }
        out_ += c;
        continue;
      }
      Status s = okStatus();
      switch (in_) {
        case In::Text: s = text(i); break;
        case In::Comment: s = comment(i); break;
        case In::Basic:
        case In::MlBasic: s = basic(i); break;
        case In::Literal:
        case In::MlLiteral: s = literal(i); break;
      }
      if (!s) return s.error();
    }
    if (in_ != In::Text && in_ != In::Comment) return bad("a string not closed before the end");
    return std::move(out_);
  }

 private:
  enum class In { Text, Comment, Basic, Literal, MlBasic, MlLiteral };

  Error bad(const std::string& what) const {
    return Error{std::string(source_) + ":" + std::to_string(line_) + ": not valid TOML: " + what};
  }
  char at(std::size_t i) const { return i < t_.size() ? t_[i] : '\0'; }

  // The code point outside ASCII at t_[i], or an error; i is left on its last byte.
  Result<std::uint32_t> nonAscii(std::size_t& i) const {
    const CodePoint cp = decodeUtf8(t_, i);
    if (cp.length == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(t_[i]));
      return bad(std::string("bytes that are not UTF-8 (at byte ") + hex + ")");
    }
    i += cp.length - 1;
    return cp.value;
  }

  Status text(std::size_t& i) {
    const char c = t_[i];
    if (static_cast<unsigned char>(c) >= 0x80)
      return bad("a character outside ASCII outside a string or comment");
    if (c == '#') {
      in_ = In::Comment;
    } else if (c == '"' || c == '\'') {
      // A string opens a key or a value: at a line's start or after a blank, = [ , . {. toml++
      // reads a quote glued to a value (`1"…"`) into its number scanner (seed regress-glued-quote).
      const char p = i == 0 ? '\n' : t_[i - 1];
      if (!lineStart_ && p != ' ' && p != '\t' &&
          std::string_view("=[,.{").find(p) == std::string_view::npos)
        return bad(std::string("a string right after '") + p + "'");
      const bool triple = at(i + 1) == c && at(i + 2) == c;
      if (c == '"') {
        in_ = triple ? In::MlBasic : In::Basic;
      } else {
        in_ = triple ? In::MlLiteral : In::Literal;
        literalStart_ = out_.size();
        literalNonAscii_ = false;
      }
      out_.append(triple ? 3 : 1, c);
      if (triple) i += 2;
      lineStart_ = false;
      return okStatus();
    } else if (c == '[' && lineStart_) {
      // Table headers must start with a key ("[.a]", "[&", "[[[1]]]" took toml++ to its
      // asserts: upstream #294, #301).
      std::size_t j = i + 1;
      if (at(j) == '[') ++j;
      while (at(j) == ' ' || at(j) == '\t') ++j;
      const char k = at(j);
      if (!(std::isalnum(static_cast<unsigned char>(k)) || k == '_' || k == '-' || k == '"' ||
            k == '\''))
        return bad("a table header must start with a key");
    }
    if (c != ' ' && c != '\t' && c != '\r') lineStart_ = false;
    out_ += c;
    return okStatus();
  }

  Status comment(std::size_t& i) {
    if (static_cast<unsigned char>(t_[i]) < 0x80) {
      out_ += t_[i];
      return okStatus();
    }
    auto cp = nonAscii(i);
    if (!cp) return cp.error();
    out_ += '?';  // a comment means nothing: any ASCII stand-in keeps the document
    return okStatus();
  }

  Status basic(std::size_t& i) {
    const char c = t_[i];
    if (static_cast<unsigned char>(c) >= 0x80) {
      auto cp = nonAscii(i);
      if (!cp) return cp.error();
      out_ += escaped(*cp);
      return okStatus();
    }
    if (c == '\\') {
      // A line-ending backslash (multi-line strings) trims the blanks and newlines after it.
      std::size_t j = i + 1;
      while (at(j) == ' ' || at(j) == '\t' || at(j) == '\r') ++j;
      if (in_ == In::MlBasic && at(j) == '\n') {
        out_ += c;
        return okStatus();  // the blanks and the newline are copied (and counted) as they come
      }
      // TOML 1.0's eight escapes (toml++ describes an unknown one outside ASCII by way of its
      // undefined lookup: seed regress-escape-non-ascii).
      const char e = at(i + 1);
      if (std::string_view("btnfr\"\\uU").find(e) == std::string_view::npos)  // also the end
        return bad("an unknown escape in a string (TOML has \\b \\t \\n \\f \\r \\\" \\\\ \\u \\U)");
      out_ += c;
      out_ += e;
      ++i;
      return okStatus();
    }
    out_ += c;
    if (c == '"') {
      if (in_ == In::Basic) {
        in_ = In::Text;
      } else if (at(i + 1) == '"' && at(i + 2) == '"') {
        out_ += "\"\"";
        in_ = In::Text;
        i += 2;
      }
    }
    return okStatus();
  }

  Status literal(std::size_t& i) {
    const char c = t_[i];
    const bool ml = in_ == In::MlLiteral;
    if (c == '\'' && (!ml || (at(i + 1) == '\'' && at(i + 2) == '\''))) {
      if (ml) i += 2;
      in_ = In::Text;
      if (literalNonAscii_)
        rewriteLiteral(ml);
      else
        out_.append(ml ? 3 : 1, '\'');
      return okStatus();
    }
    // Bytes stay as they are until the string closes (it may need rewriting).
    if (static_cast<unsigned char>(c) >= 0x80) {
      const std::size_t first = i;
      auto cp = nonAscii(i);
      if (!cp) return cp.error();
      literalNonAscii_ = true;
      out_.append(t_.substr(first, i + 1 - first));
      return okStatus();
    }
    out_ += c;
    return okStatus();
  }

  // The literal string just closed holds characters outside ASCII: write it as the basic string
  // with the same value, escaping what a basic string reads differently.
  void rewriteLiteral(bool ml) {
    const std::size_t open = ml ? 3 : 1;
    const std::string body = out_.substr(literalStart_ + open);
    out_.resize(literalStart_);
    const std::string quotes(open, '"');
    out_ += quotes;
    for (std::size_t k = 0; k < body.size(); ++k) {
      const char b = body[k];
      if (b == '\\' || b == '"') {
        out_ += '\\';
        out_ += b;
      } else if (static_cast<unsigned char>(b) >= 0x80) {
        const CodePoint cp = decodeUtf8(body, k);  // checked when it was read
        out_ += escaped(cp.value);
        k += cp.length - 1;
      } else {
        out_ += b;
      }
    }
    out_ += quotes;
  }

  std::string_view t_;
  std::string_view source_;
  std::string out_;
  In in_ = In::Text;
  int line_ = 1;
  bool lineStart_ = true;  // only blanks since the line began (outside strings)
  std::size_t literalStart_ = 0;
  bool literalNonAscii_ = false;
};

}  // namespace

Result<std::string> asciiToml(std::string_view text, std::string_view source) {
  return Converter(text, source).run();
}

}  // namespace rubble::sim
