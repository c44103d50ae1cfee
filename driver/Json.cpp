#include "driver/Json.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace aslc::driver {

const Json* Json::find(std::string_view key) const {
  if (const auto* object = std::get_if<Object>(&value)) {
    for (const auto& [name, member] : *object) {
      if (name == key) return &member;
    }
  }
  return nullptr;
}

std::optional<double> Json::number(std::string_view key) const {
  const Json* member = find(key);
  if (!member) return std::nullopt;
  if (const double* n = std::get_if<double>(&member->value)) return *n;
  return std::nullopt;
}

void Json::set(std::string key, Json member) {
  auto& object = std::get<Object>(value);
  for (auto& [name, old] : object) {
    if (name == key) {
      old = std::move(member);
      return;
    }
  }
  object.emplace_back(std::move(key), std::move(member));
}

namespace {

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  std::optional<Json> document() {
    auto v = value(0);
    skipSpace();
    if (!v || at_ != text_.size()) return std::nullopt;
    return v;
  }

 private:
  static constexpr int kMaxDepth = 64;

  void skipSpace() {
    while (at_ < text_.size() && (text_[at_] == ' ' || text_[at_] == '\n' || text_[at_] == '\r' || text_[at_] == '\t')) ++at_;
  }
  bool take(char c) {
    skipSpace();
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }
  bool word(std::string_view w) {
    if (text_.substr(at_, w.size()) != w) return false;
    at_ += w.size();
    return true;
  }

  std::optional<std::string> string() {
    if (!take('"')) return std::nullopt;
    std::string s;
    while (at_ < text_.size() && text_[at_] != '"') {
      char c = text_[at_++];
      if (c != '\\') {
        s += c;
        continue;
      }
      if (at_ >= text_.size()) return std::nullopt;
      char e = text_[at_++];
      switch (e) {
        case 'n': s += '\n'; break;
        case 't': s += '\t'; break;
        case 'r': s += '\r'; break;
        case 'b': s += '\b'; break;
        case 'f': s += '\f'; break;
        case 'u': {
          unsigned code = 0;
          if (at_ + 4 > text_.size() || std::from_chars(text_.data() + at_, text_.data() + at_ + 4, code, 16).ptr !=
                                            text_.data() + at_ + 4) {
            return std::nullopt;
          }
          at_ += 4;
          if (code < 0x80) s += static_cast<char>(code);
          else if (code < 0x800) s += {static_cast<char>(0xC0 | code >> 6), static_cast<char>(0x80 | (code & 0x3F))};
          else s += {static_cast<char>(0xE0 | code >> 12), static_cast<char>(0x80 | (code >> 6 & 0x3F)),
                     static_cast<char>(0x80 | (code & 0x3F))};
          break;
        }
        default: s += e; break;  // \" \\ \/
      }
    }
    if (!take('"')) return std::nullopt;
    return s;
  }

  std::optional<Json> value(int depth) {
    if (depth > kMaxDepth) return std::nullopt;
    skipSpace();
    if (at_ >= text_.size()) return std::nullopt;
    char c = text_[at_];
    if (c == '{') {
      ++at_;
      Json::Object object;
      if (take('}')) return Json{std::move(object)};
      do {
        auto key = string();
        if (!key || !take(':')) return std::nullopt;
        auto member = value(depth + 1);
        if (!member) return std::nullopt;
        object.emplace_back(std::move(*key), std::move(*member));
      } while (take(','));
      if (!take('}')) return std::nullopt;
      return Json{std::move(object)};
    }
    if (c == '[') {
      ++at_;
      Json::Array array;
      if (take(']')) return Json{std::move(array)};
      do {
        auto element = value(depth + 1);
        if (!element) return std::nullopt;
        array.push_back(std::move(*element));
      } while (take(','));
      if (!take(']')) return std::nullopt;
      return Json{std::move(array)};
    }
    if (c == '"') {
      auto s = string();
      if (!s) return std::nullopt;
      return Json{std::move(*s)};
    }
    if (word("true")) return Json{true};
    if (word("false")) return Json{false};
    if (word("null")) return Json{nullptr};
    double number = 0;
    auto [end, ec] = std::from_chars(text_.data() + at_, text_.data() + text_.size(), number);
    if (ec != std::errc() || end == text_.data() + at_) return std::nullopt;
    at_ = static_cast<std::size_t>(end - text_.data());
    return Json{number};
  }

  std::string_view text_;
  std::size_t at_ = 0;
};

void writeString(std::ostream& out, const std::string& s) {
  out << '"';
  for (char c : s) {
    if (c == '"' || c == '\\') out << '\\' << c;
    else if (static_cast<unsigned char>(c) < 0x20) {
      char code[8];
      std::snprintf(code, sizeof code, "\\u%04x", static_cast<unsigned>(c));
      out << code;
    } else {
      out << c;
    }
  }
  out << '"';
}

void writeNumber(std::ostream& out, double n) {
  if (std::isfinite(n) && n == std::floor(n) && std::fabs(n) < 1e15) {
    out << static_cast<long long>(n);
  } else if (std::isfinite(n)) {
    char text[32];
    std::snprintf(text, sizeof text, "%.6g", n);
    out << text;
  } else {
    out << "null";
  }
}

}  // namespace

std::optional<Json> parseJson(std::string_view text) { return Reader(text).document(); }

void writeJson(std::ostream& out, const Json& json, int indent) {
  bool compact = indent < 0;
  std::string pad(compact ? 0 : static_cast<std::size_t>(indent) + 2, ' ');
  std::visit(
      [&](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, std::nullptr_t>) {
          out << "null";
        } else if constexpr (std::is_same_v<T, bool>) {
          out << (v ? "true" : "false");
        } else if constexpr (std::is_same_v<T, double>) {
          writeNumber(out, v);
        } else if constexpr (std::is_same_v<T, std::string>) {
          writeString(out, v);
        } else if constexpr (std::is_same_v<T, Json::Array>) {
          // Arrays of scalars or short arrays stay on one line ([row, col] pairs).
          out << '[';
          for (std::size_t k = 0; k < v.size(); ++k) {
            if (k) out << (compact ? "," : ", ");
            writeJson(out, v[k], indent);
          }
          out << ']';
        } else if (compact) {
          out << '{';
          for (std::size_t k = 0; k < v.size(); ++k) {
            if (k) out << ',';
            writeString(out, v[k].name);
            out << ':';
            writeJson(out, v[k].value, indent);
          }
          out << '}';
        } else {
          out << "{";
          for (std::size_t k = 0; k < v.size(); ++k) {
            out << (k ? ",\n" : "\n") << pad;
            writeString(out, v[k].name);
            out << ": ";
            writeJson(out, v[k].value, indent + 2);
          }
          out << (v.empty() ? "}" : "\n" + std::string(static_cast<std::size_t>(indent), ' ') + "}");
        }
      },
      json.value);
}

}  // namespace aslc::driver
