#pragma once
// The PDDL lexer: one pass over the whole text into a flat token array, names lower-cased, every
// parenthesis paired with its partner (so that the parser can skip a whole list in O(1) on error).

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "artiplan/pddl/diagnostics.hpp"

namespace artiplan::pddl::detail {

enum class TokenKind : std::uint8_t { open, close, name, end };

struct Token {
  TokenKind kind = TokenKind::end;
  std::uint32_t offset = 0;  ///< into LexedText::lowered
  std::uint32_t length = 0;
  std::uint32_t line = 0;
  std::uint32_t column = 0;
  /// For open/close: the index of the partner parenthesis (the end token when there is none).
  std::uint32_t match = 0;
};

struct LexedText {
  std::string lowered;        ///< the whole input, ASCII letters lower-cased (PDDL is case-insensitive)
  std::vector<Token> tokens;  ///< always ends with one TokenKind::end token
  bool balanced = true;
};

/// Tokenizes `file->text`. Unbalanced parentheses are reported to `diagnostics` (the text is still tokenized).
LexedText lex(const std::shared_ptr<const SourceFile>& file, Diagnostics& diagnostics);

}  // namespace artiplan::pddl::detail
