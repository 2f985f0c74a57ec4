#include "dqanim/scene/json_document.hpp"

#include <exception>
#include <new>
#include <optional>
#include <vector>

namespace dqanim::scene {

using json = nlohmann::ordered_json;

TextPosition textPosition(std::string_view text, std::size_t offset) {
  if (offset > text.size()) offset = text.size();
  TextPosition position;
  for (std::size_t i = 0; i < offset; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++position.line;
      position.column = 1;
    } else if ((c & 0xC0) != 0x80) {  // not a UTF-8 continuation byte: a new character
      ++position.column;
    }
  }
  return position;
}

std::size_t findJsonNestingBeyond(std::string_view text, std::size_t max_depth) {
  std::size_t depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') {
        ++i;  // the escaped character, a quote included
      } else if (c == '"') {
        in_string = false;
      }
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

std::string escapeJsonPointerToken(std::string_view token) {
  std::string out;
  out.reserve(token.size());
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

namespace {

// Builds the DOM like nlohmann's own json_sax_dom_parser, and also keeps the JSON pointer of the
// place being parsed, refuses duplicate keys and limits the depth. Problems found here are
// recorded in `problem_` (with their pointer); syntax errors arrive through parse_error().
class DomBuilder {
 public:
  bool null() { return addValue(nullptr); }
  bool boolean(bool value) { return addValue(value); }
  bool number_integer(json::number_integer_t value) { return addValue(value); }
  bool number_unsigned(json::number_unsigned_t value) { return addValue(value); }
  bool number_float(json::number_float_t value, const json::string_t&) { return addValue(value); }
  bool string(json::string_t& value) { return addValue(std::move(value)); }
  bool binary(json::binary_t& value) { return addValue(json::binary(std::move(value))); }

  bool start_object(std::size_t) { return openContainer(json::object()); }
  bool start_array(std::size_t) { return openContainer(json::array()); }
  bool end_object() { return closeContainer(); }
  bool end_array() { return closeContainer(); }

  bool key(json::string_t& name) {
    json& object = *stack_.back();
    if (object.contains(name)) {
      problem_pointer_ = pointer() + "/" + escapeJsonPointerToken(name);
      problem_ = "duplicate key " + quotedName(name, '\'');
      return false;
    }
    object_element_ = &object[name];
    tokens_.back() = escapeJsonPointerToken(name);
    has_key_ = true;
    return true;
  }

  bool parse_error(std::size_t position, const std::string& last_token,
                   const nlohmann::detail::exception& e) {
    error_position_ = position;
    error_token_size_ = last_token.size();
    error_id_ = e.id;
    error_text_ = e.what();
    // The place of the error: the open containers, plus the pending key or the next index.
    std::string where = pointer();
    if (!stack_.empty()) {
      if (stack_.back()->is_array()) {
        where += "/" + std::to_string(stack_.back()->size());
      } else if (has_key_) {
        where += "/" + tokens_.back();
      }
    }
    error_pointer_ = where;
    return false;
  }

  json root_;
  std::optional<std::string> problem_;
  std::string problem_pointer_;
  std::optional<std::size_t> error_position_;
  std::size_t error_token_size_ = 0;
  int error_id_ = 0;
  std::string error_text_;
  std::string error_pointer_;
  bool started_ = false;  // whether any value was seen

 private:
  // The pointer of the innermost open container.
  std::string pointer() const {
    std::string out;
    // tokens_[k] is the token of container k + 1 inside container k (the current key or index).
    for (std::size_t k = 0; k + 1 < stack_.size(); ++k) out += "/" + tokens_[k];
    return out;
  }

  // Stores a value at the current place and returns where it went.
  json* place(json&& value) {
    started_ = true;
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    json& container = *stack_.back();
    if (container.is_array()) {
      tokens_.back() = std::to_string(container.size());
      container.push_back(std::move(value));
      return &container.back();
    }
    *object_element_ = std::move(value);
    has_key_ = false;
    return object_element_;
  }

  bool addValue(json&& value) {
    place(std::move(value));
    return true;
  }

  bool openContainer(json&& empty) {
    if (stack_.size() >= kMaxJsonDepth) {
      problem_pointer_ = pointer();
      if (!stack_.empty()) {
        problem_pointer_ += "/" + (stack_.back()->is_array() ? std::to_string(stack_.back()->size())
                                                             : tokens_.back());
      }
      problem_ = "nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels";
      return false;
    }
    json* added = place(std::move(empty));
    stack_.push_back(added);
    tokens_.emplace_back();
    return true;
  }

  bool closeContainer() {
    stack_.pop_back();
    tokens_.pop_back();
    return true;
  }

  std::vector<json*> stack_;
  std::vector<std::string> tokens_;
  json* object_element_ = nullptr;
  bool has_key_ = false;
};

// nlohmann's explanation without its "[json.exception...] parse error at line L, column C: " and
// "syntax error while parsing X - " prefixes (we print our own position).
std::string syntaxDetail(const std::string& what, int id) {
  std::string detail = what;
  if (!detail.empty() && detail.front() == '[') {
    const std::size_t end = detail.find("] ");
    if (end != std::string::npos) detail.erase(0, end + 2);
  }
  if (detail.rfind("parse error", 0) == 0) {
    const std::size_t colon = detail.find(": ");
    if (colon != std::string::npos) detail.erase(0, colon + 2);
  }
  if (detail.rfind("syntax error while parsing ", 0) == 0) {
    const std::size_t dash = detail.find(" - ");
    if (dash != std::string::npos) detail.erase(0, dash + 3);
  }
  if (detail.rfind("attempting to parse an empty input", 0) == 0) {
    detail = "the file is empty";
  }
  if (id == 406) {  // out_of_range.406: "number overflow parsing '1e999'"
    const std::size_t quote = detail.find('\'');
    if (quote != std::string::npos) {
      detail = "number " + detail.substr(quote) + " is out of range (not a finite double)";
    }
  }
  return sanitizeForMessage(detail);
}

}  // namespace

Result<json> parseJsonDocument(std::string_view text, std::string_view display_name) {
  const std::string name(display_name);
  try {
    DomBuilder builder;
    const bool ok = json::sax_parse(text, &builder, json::input_format_t::json,
                                    /*strict=*/true, /*ignore_comments=*/true);
    if (ok) return std::move(builder.root_);
    if (builder.problem_) {
      return Error{name + ": " + sanitizeForMessage(builder.problem_pointer_) + ": " +
                   *builder.problem_};
    }
    if (builder.error_position_) {
      // nlohmann reports the number of bytes read, the last of which is where it stopped.
      std::size_t offset = *builder.error_position_ > 0 ? *builder.error_position_ - 1 : 0;
      // A number out of range is reported at its last digit; point at its first instead.
      if (builder.error_id_ == 406 && builder.error_token_size_ > 0 &&
          offset + 1 >= builder.error_token_size_) {
        offset -= builder.error_token_size_ - 1;
      }
      const TextPosition at = textPosition(text, offset);
      // An input without any value (empty, or only whitespace and comments) deserves a plainer
      // explanation than "unexpected end of input; expected '[', '{', or a literal".
      const std::string detail =
          builder.started_ ? syntaxDetail(builder.error_text_, builder.error_id_)
          : offset + 1 >= text.size()
              ? "no JSON value (the file is empty or holds only whitespace and comments)"
              : syntaxDetail(builder.error_text_, builder.error_id_);
      std::string message = name + ":" + std::to_string(at.line) + ":" + std::to_string(at.column) +
                            ": syntax error: " + detail;
      if (!builder.error_pointer_.empty()) {
        message += " (in " + sanitizeForMessage(builder.error_pointer_) + ")";
      }
      return Error{message};
    }
    return Error{name + ": syntax error"};
  } catch (const std::bad_alloc&) {
    return Error{name + ": out of memory while reading the JSON text"};
  } catch (const std::exception& e) {
    return Error{name + ": cannot read the JSON text: " + sanitizeForMessage(e.what())};
  }
}

}  // namespace dqanim::scene
