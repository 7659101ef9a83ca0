#include "job/json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace crackfx::job {
namespace {

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}

  Status document(JsonValue* value) {
    Status status = parseValue(value, 0);
    if (!status.ok()) return status;
    skipSpace();
    if (pos_ != s_.size()) return error("unexpected text after the JSON value");
    return status;
  }

 private:
  static constexpr int kMaxDepth = 64;

  Status error(const std::string& what) const {
    int line = 1, column = 1;
    for (std::size_t i = 0; i < pos_ && i < s_.size(); ++i) {
      if (s_[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    return Status::error(what + " at line " + std::to_string(line) + ", column " +
                         std::to_string(column));
  }

  void skipSpace() {
    while (pos_ < s_.size() &&
           (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\n' || s_[pos_] == '\r')) {
      ++pos_;
    }
  }

  bool consume(const char* word) {
    std::size_t n = std::char_traits<char>::length(word);
    if (s_.compare(pos_, n, word) != 0) return false;
    pos_ += n;
    return true;
  }

  Status parseValue(JsonValue* v, int depth) {
    if (depth > kMaxDepth) return error("JSON nested too deeply");
    skipSpace();
    if (pos_ >= s_.size()) return error("unexpected end of the JSON text");
    char c = s_[pos_];
    if (c == '{') return parseObject(v, depth);
    if (c == '[') return parseArray(v, depth);
    if (c == '"') {
      v->kind = JsonValue::Kind::String;
      return parseString(&v->text);
    }
    if (consume("true")) {
      v->kind = JsonValue::Kind::Bool;
      v->boolean = true;
      return Status::success();
    }
    if (consume("false")) {
      v->kind = JsonValue::Kind::Bool;
      return Status::success();
    }
    if (consume("null")) return Status::success();
    return parseNumber(v);
  }

  Status parseNumber(JsonValue* v) {
    const char* begin = s_.c_str() + pos_;
    char* end = nullptr;
    double d = std::strtod(begin, &end);
    if (end == begin || !std::isfinite(d)) return error("expected a value");
    v->kind = JsonValue::Kind::Number;
    v->number = d;
    v->text.assign(begin, std::size_t(end - begin));
    pos_ += std::size_t(end - begin);
    return Status::success();
  }

  Status parseString(std::string* out) {
    ++pos_;  // opening quote
    out->clear();
    while (pos_ < s_.size() && s_[pos_] != '"') {
      char c = s_[pos_++];
      if (c != '\\') {
        *out += c;
        continue;
      }
      if (pos_ >= s_.size()) break;
      char e = s_[pos_++];
      switch (e) {
        case 'n':
          *out += '\n';
          break;
        case 't':
          *out += '\t';
          break;
        case 'r':
          *out += '\r';
          break;
        case 'b':
          *out += '\b';
          break;
        case 'f':
          *out += '\f';
          break;
        case 'u': {
          if (pos_ + 4 > s_.size()) return error("bad \\u escape");
          unsigned code = unsigned(std::strtoul(s_.substr(pos_, 4).c_str(), nullptr, 16));
          pos_ += 4;
          appendUtf8(code, out);
          break;
        }
        default:
          *out += e;  // \" \\ \/
      }
    }
    if (pos_ >= s_.size()) return error("unterminated string");
    ++pos_;  // closing quote
    return Status::success();
  }

  static void appendUtf8(unsigned code, std::string* out) {
    if (code < 0x80) {
      *out += char(code);
    } else if (code < 0x800) {
      *out += char(0xC0 | (code >> 6));
      *out += char(0x80 | (code & 0x3F));
    } else {
      *out += char(0xE0 | (code >> 12));
      *out += char(0x80 | ((code >> 6) & 0x3F));
      *out += char(0x80 | (code & 0x3F));
    }
  }

  Status parseArray(JsonValue* v, int depth) {
    v->kind = JsonValue::Kind::Array;
    ++pos_;
    skipSpace();
    if (pos_ < s_.size() && s_[pos_] == ']') {
      ++pos_;
      return Status::success();
    }
    while (true) {
      JsonValue item;
      Status status = parseValue(&item, depth + 1);
      if (!status.ok()) return status;
      v->items.push_back(std::move(item));
      skipSpace();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == ']') {
        ++pos_;
        return Status::success();
      }
      return error("expected ',' or ']' in an array");
    }
  }

  Status parseObject(JsonValue* v, int depth) {
    v->kind = JsonValue::Kind::Object;
    ++pos_;
    skipSpace();
    if (pos_ < s_.size() && s_[pos_] == '}') {
      ++pos_;
      return Status::success();
    }
    while (true) {
      skipSpace();
      if (pos_ >= s_.size() || s_[pos_] != '"') return error("expected a quoted name");
      std::string key;
      Status status = parseString(&key);
      if (!status.ok()) return status;
      skipSpace();
      if (pos_ >= s_.size() || s_[pos_] != ':') return error("expected ':' after a name");
      ++pos_;
      JsonValue member;
      status = parseValue(&member, depth + 1);
      if (!status.ok()) return status;
      v->members.emplace_back(std::move(key), std::move(member));
      skipSpace();
      if (pos_ < s_.size() && s_[pos_] == ',') {
        ++pos_;
        continue;
      }
      if (pos_ < s_.size() && s_[pos_] == '}') {
        ++pos_;
        return Status::success();
      }
      return error("expected ',' or '}' in an object");
    }
  }

  const std::string& s_;
  std::size_t pos_ = 0;
};

}  // namespace

Status parseJson(const std::string& text, JsonValue* value) {
  *value = JsonValue();
  return Parser(text).document(value);
}

std::string jsonQuote(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += char(c);
        }
    }
  }
  return out + "\"";
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char buf[32];
  // Whole numbers in plain digits (150, not 1.5e+02); others in the shortest exact form.
  if (std::fabs(value) < 1e15 && std::floor(value) == value) {
    std::snprintf(buf, sizeof buf, "%.0f", value);
    return buf;
  }
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

}  // namespace crackfx::job
