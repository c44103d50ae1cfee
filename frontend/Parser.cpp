#include "frontend/Parser.h"

#include <algorithm>

#include "AgentSpeakLexer.h"
#include "AgentSpeakParser.h"
#include "frontend/AstBuilder.h"
#include "frontend/SyntaxError.h"
#include "support/Utf8.h"

namespace aslc {

namespace {

using aslc_antlr::AgentSpeakLexer;
using aslc_antlr::AgentSpeakParser;
using frontend::AstBuilder;
using frontend::SyntaxFailure;

// Feeds ANTLR one "character" per byte, so token positions are byte offsets
// into the source, as every location in aslc is. Valid UTF-8 is checked
// before lexing; bytes >= 0x80 only occur inside strings and comments, or
// become ERROR_CHAR tokens.
class ByteStream : public antlr4::ANTLRInputStream {
 public:
  ByteStream(std::string_view bytes, const std::string& sourceName) {
    _data.resize(bytes.size());
    for (std::size_t i = 0; i < bytes.size(); ++i) _data[i] = static_cast<unsigned char>(bytes[i]);
    p = 0;
    name = sourceName;
  }
};

// Thrown by the error strategy at the first syntax error of an item.
struct ItemFailed {};

// Records the first error of an item and abandons the item: recovery is
// done by the caller, between items, where it cannot cascade.
class FirstErrorStrategy : public antlr4::DefaultErrorStrategy {
 public:
  std::optional<SyntaxFailure> failure;
  std::size_t itemStart = 0;

  void reportError(antlr4::Parser* parser, const antlr4::RecognitionException& e) override {
    record(parser, e.getOffendingToken(), e.getExpectedTokens());
  }
  void recover(antlr4::Parser*, std::exception_ptr) override { throw ItemFailed{}; }
  antlr4::Token* recoverInline(antlr4::Parser* parser) override {
    record(parser, parser->getCurrentToken(), parser->getExpectedTokens());
    throw ItemFailed{};
  }
  // At a block or loop decision, a token that cannot start any alternative
  // is an error here, with the alternatives as the expected set (later, only
  // the token after the block would be expected). Never recovers.
  void sync(antlr4::Parser* parser) override {
    const antlr4::atn::ATN& atn = parser->getATN();
    antlr4::atn::ATNState* state = atn.states[parser->getState()];
    antlr4::misc::IntervalSet next = atn.nextTokens(state);
    std::size_t la = parser->getTokenStream()->LA(1);
    if (next.contains(antlr4::Token::EPSILON) || next.contains(la)) return;
    switch (state->getStateType()) {
      case antlr4::atn::ATNState::BLOCK_START:
      case antlr4::atn::ATNState::STAR_BLOCK_START:
      case antlr4::atn::ATNState::PLUS_BLOCK_START:
      case antlr4::atn::ATNState::STAR_LOOP_ENTRY:
      case antlr4::atn::ATNState::PLUS_LOOP_BACK:
      case antlr4::atn::ATNState::STAR_LOOP_BACK:
        record(parser, parser->getCurrentToken(), parser->getExpectedTokens());
        throw ItemFailed{};
      default:
        return;
    }
  }

 private:
  void record(antlr4::Parser* parser, antlr4::Token* token, const antlr4::misc::IntervalSet& expected) {
    if (failure) return;
    if (!token) token = parser->getCurrentToken();
    auto* ctx = parser->getContext();
    failure = SyntaxFailure{itemStart, token->getTokenIndex(), expected, ctx ? ctx->getRuleIndex() : 0};
  }
};

// Reports NUL bytes and invalid UTF-8; returns false if there were any.
bool checkEncoding(FileId file, std::string_view text, DiagnosticEngine& diags) {
  constexpr unsigned kMaxReports = 5;
  unsigned reports = 0;
  static const char* hex = "0123456789ABCDEF";
  for (std::size_t i = 0; i < text.size() && reports < kMaxReports;) {
    auto c = static_cast<unsigned char>(text[i]);
    auto at = static_cast<std::uint32_t>(i);
    if (c == 0) {
      diags.report(DiagId::NulByte, {file, at, at + 1});
      return false;  // a binary file: one error is enough
    }
    std::size_t n = utf8::sequenceLength(text, i);
    if (n == 0) {
      diags.report(DiagId::InvalidUtf8, {file, at, at + 1}, {std::string{hex[c >> 4], hex[c & 15]}});
      ++reports;
      n = 1;
    }
    i += n;
  }
  return reports == 0;
}

// Lexes a file and parses it one top-level item at a time.
class ItemParser {
 public:
  ItemParser(FileId file, const SourceManager& sources, DiagnosticEngine& diags)
      : file_(file),
        sources_(sources),
        diags_(diags),
        input_(sources.contents(file), sources.name(file)),
        lexer_(&input_),
        stream_(&lexer_),
        parser_(&stream_) {
    lexer_.removeErrorListeners();
    parser_.removeErrorListeners();
    parser_.setErrorHandler(strategy_);
    stream_.fill();
    tokens_ = stream_.getTokens();
  }

  // Calls `parseOne(parser)` for each item until the end of the file.
  template <typename ParseOne>
  void run(ParseOne parseOne) {
    auto* interpreter = parser_.getInterpreter<antlr4::atn::ParserATNSimulator>();
    std::size_t start = 0;
    while (tokens_[start]->getType() != antlr4::Token::EOF && !diags_.stopped()) {
      if (std::size_t resume; tooDeep(start, resume)) {
        start = resume;
        continue;
      }
      // SLL prediction is fast and almost always enough; on failure the
      // item is parsed again with full LL before an error is reported.
      bool ok = false;
      for (auto mode : {antlr4::atn::PredictionMode::SLL, antlr4::atn::PredictionMode::LL}) {
        interpreter->setPredictionMode(mode);
        stream_.seek(start);
        strategy_->failure.reset();
        strategy_->itemStart = start;
        try {
          parseOne(parser_);
          ok = true;
          break;
        } catch (const ItemFailed&) {
        }
        parser_.getTreeTracker().reset();
      }
      if (ok) {
        parser_.getTreeTracker().reset();
        start = stream_.index();
        continue;
      }
      std::size_t resume = frontend::reportSyntaxError(*strategy_->failure, tokens_, parser_.getVocabulary(),
                                                       file_, sources_, diags_);
      start = std::max(resume, start + 1);
      if (start >= tokens_.size()) break;
    }
  }

 private:
  // Nesting too deep for a recursive-descent parser is reported, and the
  // item skipped, before ANTLR ever sees it. Brackets nest, and so do runs
  // of prefix operators (`not not ...`, `- - ...`) and chains of the
  // right-associative `**`.
  bool tooDeep(std::size_t start, std::size_t& resume) {
    using T = AgentSpeakLexer;
    std::size_t depth = 0;
    std::size_t prefixRun = 0;
    std::size_t powerRun = 0;
    bool afterOperand = false;  // a '-' or '+' here is binary
    for (std::size_t i = start; i < tokens_.size(); ++i) {
      std::size_t type = tokens_[i]->getType();
      if (type == antlr4::Token::EOF || (type == T::DOT && depth == 0)) return false;
      bool prefix = type == T::NOT || type == T::TILDE || ((type == T::MINUS || type == T::PLUS) && !afterOperand);
      prefixRun = prefix ? prefixRun + 1 : 0;
      if (type == T::POW) {
        ++powerRun;
      } else if (!prefix && !afterOperandToken(type) && !frontend::isOpener(type) && !frontend::isCloser(type)) {
        powerRun = 0;  // any other operator ends the chain
      }
      if (frontend::isOpener(type)) {
        ++depth;
      } else if (frontend::isCloser(type) && depth > 0) {
        --depth;
      }
      afterOperand = afterOperandToken(type);
      if (depth + prefixRun + powerRun > kMaxBracketNesting) {
        auto at = static_cast<std::uint32_t>(tokens_[i]->getStartIndex());
        auto end = static_cast<std::uint32_t>(tokens_[i]->getStopIndex() + 1);
        diags_.report(DiagId::NestingTooDeep, {file_, at, end}, {std::to_string(kMaxBracketNesting)});
        resume = skipPastItem(i, depth);
        return true;
      }
    }
    return false;
  }

  // Tokens after which a '-' or '+' is a binary operator.
  static bool afterOperandToken(std::size_t type) {
    using T = AgentSpeakLexer;
    switch (type) {
      case T::ATOM: case T::VAR: case T::UNNAMEDVAR: case T::NUMBER: case T::STRING: case T::QUOTED_ATOM:
      case T::TRUE: case T::FALSE: case T::RPAREN: case T::RBRACKET: case T::RBRACE:
        return true;
      default:
        return false;
    }
  }

  std::size_t skipPastItem(std::size_t i, std::size_t depth) {
    for (++i; i < tokens_.size(); ++i) {
      std::size_t type = tokens_[i]->getType();
      if (type == antlr4::Token::EOF) return i;
      if (frontend::isOpener(type)) {
        ++depth;
      } else if (frontend::isCloser(type) && depth > 0) {
        --depth;
      } else if (type == AgentSpeakLexer::DOT && depth == 0) {
        return i + 1;
      }
    }
    return tokens_.size() - 1;
  }

  FileId file_;
  const SourceManager& sources_;
  DiagnosticEngine& diags_;
  ByteStream input_;
  AgentSpeakLexer lexer_;
  antlr4::CommonTokenStream stream_;
  AgentSpeakParser parser_;
  std::shared_ptr<FirstErrorStrategy> strategy_ = std::make_shared<FirstErrorStrategy>();
  std::vector<antlr4::Token*> tokens_;
};

// An internal action of another name whose C name (each '.' a '_',
// codegen/Emitter.h actionSymbol) is that of `decl`, or null.
const InterfaceDecl* sameCName(const Interface& declared, const InterfaceDecl& decl) {
  if (decl.kind != InterfaceDecl::Kind::Internal) return nullptr;
  auto flat = [](std::string name) {
    std::replace(name.begin(), name.end(), '.', '_');
    return name;
  };
  for (const InterfaceDecl& d : declared.decls()) {
    if (d.kind == decl.kind && d.name != decl.name && flat(d.name) == flat(decl.name)) return &d;
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<ast::Agent> parseAgent(FileId file, const SourceManager& sources, DiagnosticEngine& diags) {
  auto agent = std::make_unique<ast::Agent>();
  agent->file = file;
  if (!checkEncoding(file, sources.contents(file), diags)) return agent;
  ItemParser items(file, sources, diags);
  AstBuilder builder(sources, file, diags);
  items.run([&](AgentSpeakParser& parser) { builder.addItem(parser.item(), *agent); });
  builder.finish(*agent);
  return agent;
}

void parseInterface(FileId file, const SourceManager& sources, DiagnosticEngine& diags, Interface& into) {
  if (!checkEncoding(file, sources.contents(file), diags)) return;
  ItemParser items(file, sources, diags);
  AstBuilder builder(sources, file, diags);
  items.run([&](AgentSpeakParser& parser) {
    if (auto decl = builder.interfaceDecl(parser.interfaceDecl())) {
      if (const InterfaceDecl* other = sameCName(into, *decl)) {
        diags.report(DiagId::InvalidInterfaceDecl, decl->nameRange,
                     {"'" + decl->name + "' and '" + other->name + "' would be the same C function; rename one"})
            .note(other->nameRange, "'" + other->name + "' is declared here");
        return;
      }
      SourceRange at = decl->nameRange;
      std::string what = decl->phase.empty() ? decl->name + "/" + std::to_string(decl->params.size())
                                             : decl->name + "(" + decl->phase + ")";
      std::vector<std::string> args{std::string(spelling(decl->kind)), what};
      if (const InterfaceDecl* previous = into.add(std::move(*decl))) {
        diags.report(DiagId::DuplicateInterfaceDecl, at, std::move(args)).note(previous->nameRange, "previously declared here");
      }
    }
  });
}

}  // namespace aslc
