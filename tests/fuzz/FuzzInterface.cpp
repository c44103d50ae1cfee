// libFuzzer target: one interface file (.asi) through its parser, then the
// declarations it made read back, as an agent's checks would.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "frontend/Parser.h"
#include "support/DiagnosticPrinters.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace aslc;
  SourceManager sources;
  std::ostringstream printed;
  TextDiagnosticPrinter printer(printed, sources, false);
  DiagnosticEngine diags(printer);
  FileId file = sources.addBuffer("fuzz.asi", std::string(reinterpret_cast<const char*>(data), size));
  Interface interface;
  parseInterface(file, sources, diags, interface);
  for (const InterfaceDecl& decl : interface.decls()) {
    // Every declaration is found again under its kind, name and arity (and
    // a cycle budget's phase), and its ranges lie in the file.
    if (interface.find(decl.kind, decl.name, decl.params.size(), decl.phase) == nullptr) __builtin_trap();
    for (const SourceRange& range : {decl.range, decl.nameRange}) {
      if (!range.valid()) continue;
      if (range.begin > range.end || range.end > size) __builtin_trap();
      (void)sources.text(range);
    }
  }
  diags.finish();
  return 0;
}
