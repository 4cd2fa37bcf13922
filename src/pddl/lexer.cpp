// A hand-written lexer: linear in the input, no regex, no allocation per token.
#include "lexer.hpp"

#include <limits>
#include <optional>
#include <string>
#include <utility>

namespace artiplan::pddl::detail {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v';
}
bool ends_name(char c) {
  return is_space(c) || c == '(' || c == ')' || c == ';';
}
bool is_letter(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

// Warnings for repaired tokens, capped so that a generated file with the same quirk on every line gives a
// short report: the first few located, then one count.
class QuirkReporter {
 public:
  QuirkReporter(const std::shared_ptr<const SourceFile>& file, Diagnostics& diagnostics)
      : file_(file), diagnostics_(diagnostics) {}
  /// `message()` builds the text only for the warnings that are reported one by one.
  template <typename MakeMessage>
  void warn(std::uint32_t line, std::uint32_t column, MakeMessage message) {
    if (++count_ <= kLocated) {
      diagnostics_.warning(Location{file_, line, column}, message());
    } else if (!first_unreported_.known()) {
      first_unreported_ = Location{file_, line, column};
    }
  }
  void finish() {
    if (count_ > kLocated) {
      diagnostics_.warning(first_unreported_,
                           std::to_string(count_ - kLocated) + " more repaired tokens like the above, the first here");
    }
  }

 private:
  static constexpr std::size_t kLocated = 20;
  const std::shared_ptr<const SourceFile>& file_;
  Diagnostics& diagnostics_;
  std::size_t count_ = 0;
  Location first_unreported_;
};

Location location_of(const std::shared_ptr<const SourceFile>& file, const Token& token) {
  return Location{file, token.line, token.column};
}

std::string_view text_of(const LexedText& lexed, const Token& token) {
  return std::string_view(lexed.lowered).substr(token.offset, token.length);
}

bool is_section_keyword(std::string_view name) {
  static constexpr std::string_view kSections[] = {
      ":requirements",    ":types",  ":constants", ":predicates", ":functions", ":action", ":derived",
      ":durative-action", ":domain", ":objects",   ":init",       ":goal",      ":metric", ":constraints"};
  for (std::string_view section : kSections) {
    if (name == section) return true;
  }
  return false;
}

// The first '(' that starts a section while nested deeper than directly inside the define, with the list
// around it: (enclosing '(' index, section '(' index).
std::optional<std::pair<std::uint32_t, std::uint32_t>> find_nested_section(const LexedText& lexed) {
  std::vector<std::uint32_t> stack;
  for (std::uint32_t i = 0; i + 1 < lexed.tokens.size(); ++i) {
    const Token& token = lexed.tokens[i];
    if (token.kind == TokenKind::open) {
      const Token& next = lexed.tokens[i + 1];
      if (stack.size() >= 2 && next.kind == TokenKind::name && is_section_keyword(text_of(lexed, next))) {
        return std::make_pair(stack.back(), i);
      }
      stack.push_back(i);
    } else if (token.kind == TokenKind::close && !stack.empty()) {
      stack.pop_back();
    }
  }
  return std::nullopt;
}

}  // namespace

LexedText lex(const std::shared_ptr<const SourceFile>& file, Diagnostics& diagnostics) {
  LexedText out;
  const std::string& text = file->text;
  if (text.size() >= std::numeric_limits<std::uint32_t>::max()) {
    diagnostics.error(Location{file, 0, 0}, "input file is too large (4 GiB or more)");
    out.tokens.push_back(Token{});
    out.balanced = false;
    return out;
  }
  out.lowered = text;
  for (char& c : out.lowered) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  out.tokens.reserve(text.size() / 4 + 1);

  std::vector<std::uint32_t> open_stack;  // indices of '(' tokens still waiting for their ')'
  std::uint32_t line = 1;
  std::size_t line_start = 0;
  std::vector<std::uint32_t> stray_closes;
  const std::size_t size = text.size();
  std::size_t i = 0;
  QuirkReporter quirks(file, diagnostics);
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) {
    // Windows editors write it; columns count from after it, as an editor shows them.
    quirks.warn(1, 1, [] { return std::string("UTF-8 byte order mark at the start of the file ignored"); });
    i = line_start = 3;
  }
  bool reported_non_ascii = false;
  while (i < size) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      line_start = ++i;
      continue;
    }
    if (is_space(c)) {
      ++i;
      continue;
    }
    if (c == ';') {  // comment to the end of the line
      while (i < size && text[i] != '\n') ++i;
      continue;
    }
    const auto column = static_cast<std::uint32_t>(i - line_start + 1);
    if (c == '#' && i + 1 < size && text[i + 1] == '|') {
      // Common Lisp block comments are no PDDL: neither FF nor Fast Downward reads them.
      diagnostics.error(Location{file, line, column},
                        "block comment '#| ... |#' is not PDDL (FF and Fast Downward refuse it); use ';' comments");
      std::size_t end = text.find("|#", i + 2);
      end = end == std::string::npos ? size : end + 2;
      for (; i < end; ++i) {
        if (text[i] == '\n') {
          ++line;
          line_start = i + 1;
        }
      }
      continue;
    }
    Token token;
    token.offset = static_cast<std::uint32_t>(i);
    token.line = line;
    token.column = column;
    const auto index = static_cast<std::uint32_t>(out.tokens.size());
    if (c == '(') {
      token.kind = TokenKind::open;
      token.length = 1;
      open_stack.push_back(index);
      ++i;
    } else if (c == ')') {
      token.kind = TokenKind::close;
      token.length = 1;
      if (open_stack.empty()) {
        stray_closes.push_back(index);
      } else {
        token.match = open_stack.back();
        out.tokens[open_stack.back()].match = index;
        open_stack.pop_back();
      }
      ++i;
    } else if (c == '-' && i + 1 < size && is_letter(text[i + 1])) {
      // `?j -joint`: a name never starts with '-', so this is the typed-list dash glued to its type.
      std::size_t end = i + 1;
      while (end < size && !ends_name(text[end]) && text[end] != '?') ++end;
      quirks.warn(line, column, [&] {
        const std::string type(text, i + 1, end - i - 1);
        return "'-' glued to the type name '" + type + "'; read as '- " + type + "'";
      });
      token.kind = TokenKind::name;
      token.length = 1;
      ++i;
    } else {
      token.kind = TokenKind::name;
      std::size_t end = i + 1;
      bool non_ascii = (static_cast<unsigned char>(c) & 0x80) != 0;
      while (end < size && !ends_name(text[end]) && text[end] != '?') {
        non_ascii |= (static_cast<unsigned char>(text[end]) & 0x80) != 0;
        ++end;
      }
      if (end < size && text[end] == '?') {
        // `(aircraft?a)`: '?' cannot occur inside a name; it starts the next variable.
        quirks.warn(line, static_cast<std::uint32_t>(end - line_start + 1), [&] {
          std::size_t run_end = end + 1;
          while (run_end < size && !ends_name(text[run_end])) ++run_end;
          return "'?' inside the name '" + std::string(text, i, run_end - i) + "'; read as '" +
                 std::string(text, i, end - i) + "' followed by a variable";
        });
      }
      if (non_ascii && !reported_non_ascii) {
        reported_non_ascii = true;
        diagnostics.error(Location{file, line, column},
                          "non-ASCII character in the name '" + std::string(text, i, end - i) +
                              "' (PDDL names are ASCII; FF and Fast Downward refuse it too; any bytes are fine in "
                              "';' comments)");
      }
      token.length = static_cast<std::uint32_t>(end - i);
      i = end;
    }
    out.tokens.push_back(token);
  }
  quirks.finish();
  Token end_token;
  end_token.kind = TokenKind::end;
  end_token.offset = static_cast<std::uint32_t>(size);
  end_token.line = line;
  end_token.column = static_cast<std::uint32_t>(size - line_start + 1);
  const auto end_index = static_cast<std::uint32_t>(out.tokens.size());
  end_token.match = end_index;
  out.tokens.push_back(end_token);

  for (std::uint32_t stray : stray_closes) {
    out.tokens[stray].match = end_index;
    diagnostics.error(location_of(file, out.tokens[stray]), "unbalanced parentheses: ')' without a matching '('");
  }
  if (!open_stack.empty()) {
    const std::size_t unclosed = open_stack.size();
    std::string message = "unbalanced parentheses: '(' is never closed (" + std::to_string(unclosed) +
                          (unclosed == 1 ? " list" : " lists") + " open at the end of the file)";
    Location where = location_of(file, out.tokens[open_stack.back()]);
    // A missing ')' shows where a section starts inside another list: point at that list instead.
    if (const auto nested = find_nested_section(out)) {
      where = location_of(file, out.tokens[nested->first]);
      message += "; the section '" + std::string(text_of(out, out.tokens[nested->second + 1])) + "' at " +
                 std::to_string(out.tokens[nested->second].line) + ":" +
                 std::to_string(out.tokens[nested->second].column) + " starts inside this list";
    }
    diagnostics.error(where, std::move(message));
    for (std::uint32_t open : open_stack) out.tokens[open].match = end_index;
  }
  out.balanced = stray_closes.empty() && open_stack.empty();
  return out;
}

}  // namespace artiplan::pddl::detail
