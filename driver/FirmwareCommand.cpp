// `aslc firmware`: the agent compiled and linked with a board's firmware
// (targets/BOARD/, on its chip's start-up in targets/CHIP/) into an image
// to flash: a UF2 file or an ELF executable.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <map>
#include <sstream>

#include "codegen/AgentModel.h"
#include "driver/Commands.h"
#include "driver/Firmware.h"
#include "driver/Latency.h"
#include "driver/FirmwareImage.h"
#include "driver/Pipeline.h"
#include "driver/Process.h"
#include "driver/RunAgent.h"
#include "driver/Targets.h"

namespace aslc::driver {

namespace fs = std::filesystem;

namespace {

const char* const kFirmwareHelp =
    "Usage: aslc firmware FILE.asl --board NAME -o OUT.uf2|OUT.elf [-I DIR]... [--map FILE]\n"
    "                     [--interface FILE.asi]... [--lib FILE.c]... [--no-phase-pins]\n"
    "\n"
    "Compiles the agent and links it with the board's firmware into an image for\n"
    "the robot: a UF2 file (copy it to the RPI-RP2 drive that appears when the\n"
    "board starts with BOOTSEL held, see docs/firmware.md) or an ELF executable,\n"
    "as the suffix of OUT says. Prints the image's flash and RAM, per part.\n"
    "\n"
    "Options:\n"
    "  --board NAME     the board: pololu-3pi-2040 (the agent may use its interface,\n"
    "                   targets/NAME/NAME.asi)\n"
    "  -o OUT           the image: OUT.uf2 or OUT.elf\n"
    "  -I DIR           also look for included files in DIR (repeatable)\n"
    "  --map FILE       also write the linker's map of the image\n"
    "  --interface FILE.asi  more declarations besides the board's: the agent's own\n"
    "                   actions and internal actions (repeatable)\n"
    "  --lib FILE.c     C code that implements them, compiled into the image\n"
    "                   (include \"agent.h\", the header 'aslc compile --emit=header'\n"
    "                   writes; repeatable)\n"
    "  --no-phase-pins  leave the phase-marker pins alone (docs/firmware.md)\n"
    "  -h, --help       show this help\n"
    "\n";

const char* const kFirmwareExit =
    "\nExit status: 0 success, 1 errors in the input or an output that cannot be\n"
    "written, 2 usage error, 5 the firmware could not be built (a tool is missing\n"
    "or failed).\n";

// A board with a firmware: its sources, on those of its chip.
struct FirmwareBoard {
  std::string name, chip;
  std::vector<std::string> chipSources, boardSources;
  std::uint32_t flashBytes, ramBytes;
};

const FirmwareBoard kBoards[] = {
    {"pololu-3pi-2040", "rp2040",
     {"boot2_generic_03h.S", "firmware_start.c", "chip.c", "memory_functions.c"},
     {"board.c", "line_sensors.c", "maze_api.c", "main.c"},
     16u << 20, 264u << 10},
};

// The agent's symbol prefix in `aslc firmware`'s image (main.c calls
// ASLC_AGENT's _init and _step).
const char* const kAgentName = "agent";

struct Request {
  bool help = false;
  std::string agentPath, board, output, map;
  std::vector<std::string> interfaces, libraries;  // the user's, besides the board's
  bool phasePins = true;
  IncludeSearch includes;
  DiagnosticFlags diagnostics;
};

bool endsWith(const std::string& text, std::string_view suffix) {
  return text.size() > suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Request parseArguments(Arguments& args) {
  static constexpr std::string_view kOptions[] = {"--board", "-o", "-I", "--map", "--interface", "--lib", "--no-phase-pins",
                                                  "--help", "--color", "--diagnostics-format", "--error-limit", "-Werror"};
  Request r;
  while (!args.done()) {
    if (args.flag("--help") || args.flag("-h")) {
      r.help = true;
    } else if (args.diagnosticFlag(r.diagnostics)) {
    } else if (auto board = args.value("--board")) {
      r.board = *board;
    } else if (auto out = args.value("-o")) {
      r.output = *out;
    } else if (auto dir = args.value("-I")) {
      r.includes.sourcePath.push_back(*dir);
    } else if (auto map = args.value("--map")) {
      r.map = *map;
    } else if (auto interface = args.value("--interface")) {
      r.interfaces.push_back(*interface);
    } else if (auto library = args.value("--lib")) {
      r.libraries.push_back(*library);
    } else if (args.flag("--no-phase-pins")) {
      r.phasePins = false;
    } else if (args.peek().size() > 1 && args.peek()[0] == '-') {
      args.unknown(kOptions);
    } else if (r.agentPath.empty()) {
      r.agentPath = args.take();
    } else {
      throw UsageError{"more than one agent file given ('" + r.agentPath + "' and '" + args.peek() + "')"};
    }
  }
  if (r.help) return r;
  if (r.agentPath.empty()) throw UsageError{"no agent file given"};
  if (r.board.empty()) throw UsageError{"no board given (--board NAME; boards with a firmware: pololu-3pi-2040)"};
  if (r.output.empty()) throw UsageError{"no output file given (-o OUT.uf2 or -o OUT.elf)"};
  if (!endsWith(r.output, ".uf2") && !endsWith(r.output, ".elf")) {
    throw UsageError{"cannot tell the kind of image from the name '" + r.output + "'; name it OUT.uf2 or OUT.elf"};
  }
  return r;
}

const FirmwareBoard& findBoard(const std::string& name) {
  for (const FirmwareBoard& board : kBoards) {
    if (board.name == name) return board;
  }
  boardInterface(name);  // a usage error if there is no such board at all
  throw UsageError{"board '" + name + "' has no firmware yet (boards with a firmware: pololu-3pi-2040)"};
}

// ------------------------------------------------------------ building

// The path of libgcc for the Cortex-M0+ (division and float helpers the
// agent object and the C code may call); empty (reported) if the ARM GCC
// that has it cannot be run.
std::string libgccPath(const fs::path& dir) {
  fs::path out = dir / "libgcc.txt";
  std::vector<std::string> ask = {"arm-none-eabi-gcc", "-mcpu=cortex-m0plus", "-mthumb", "-print-libgcc-file-name"};
  if (!buildStep(ask, out, "the firmware")) return {};
  std::string path = readText(out);
  while (!path.empty() && (path.back() == '\n' || path.back() == '\r')) path.pop_back();
  return path;
}

// Compiles the firmware's sources and the user's (`libraries`) and links
// them with the agent object; the ELF file's path, or empty (reported) if a
// step failed.
fs::path buildFirmware(const FirmwareBoard& board, const std::string& agentName, bool phasePins, const fs::path& dir,
                       const fs::path& mapPath, const std::vector<std::string>& libraries) {
  fs::path targets = targetsDirectory();
  fs::path chipDir = targets / board.chip, boardDir = targets / board.name, coreDir = targets / "cortex-m0plus";
  std::vector<std::string> compile = {"clang-19", "--target=thumbv6m-none-eabi", "-mcpu=cortex-m0plus", "-mthumb",
                                      "-Os", "-ffreestanding", "-nostdlib", "-ffunction-sections", "-fdata-sections",
                                      "-std=c11", "-Wall", "-Wextra", "-Werror",
                                      "-DASLC_AGENT=" + agentName,
                                      "-DASLC_PHASE_PINS=" + std::string(phasePins ? "1" : "0"),
                                      "-I" + dir.string(), "-I" + coreDir.string(), "-I" + chipDir.string(),
                                      "-I" + boardDir.string()};
  std::vector<std::string> objects;
  // Objects in a folder per part: the link map tells the parts apart by it.
  for (const auto& [part, sourceDir, sources] : {std::tuple{"chip", chipDir, &board.chipSources},
                                                 std::tuple{"board", boardDir, &board.boardSources}}) {
    fs::create_directories(dir / part);
    for (const std::string& source : *sources) {
      std::string object = (dir / part / (source + ".o")).string();
      std::vector<std::string> command = compile;
      command.insert(command.end(), {"-c", (sourceDir / source).string(), "-o", object});
      if (!buildStep(command, dir / "build.log", "the firmware")) return {};
      objects.push_back(object);
    }
  }
  // The user's C code with the same flags, but for -Werror: its warnings
  // are its author's to weigh.
  fs::create_directories(dir / "user");
  for (std::size_t k = 0; k < libraries.size(); ++k) {
    std::string object = (dir / "user" / (std::to_string(k) + "-" + fs::path(libraries[k]).filename().string() + ".o")).string();
    std::vector<std::string> command;
    std::copy_if(compile.begin(), compile.end(), std::back_inserter(command), [](const std::string& f) { return f != "-Werror"; });
    command.insert(command.end(), {"-c", libraries[k], "-o", object});
    if (!buildStep(command, dir / "build.log", "the firmware")) return {};
    objects.push_back(object);
  }
  std::string libgcc = libgccPath(dir);
  if (libgcc.empty()) return {};
  fs::path elf = dir / "firmware.elf";
  std::vector<std::string> link = {"ld.lld", "-T", (boardDir / "memory.ld").string(), "-L", chipDir.string(),
                                   "--gc-sections", "-Map", mapPath.string(), "-o", elf.string()};
  link.insert(link.end(), objects.begin(), objects.end());
  link.insert(link.end(), {(dir / "agent" / "agent.o").string(), libgcc});
  if (!buildStep(link, dir / "build.log", "the firmware")) return {};
  return elf;
}

// ------------------------------------------------------------ sizes

struct PartSize {
  std::uint64_t flash = 0, ram = 0;
};

// Flash and RAM per part, from ld.lld's map: each input section line
// names its object ("DIR/PART/NAME.o:(SECTION)"); its output section says
// where it lives (.ram_text and .data: in both).
std::map<std::string, PartSize> partSizes(const std::string& map) {
  std::map<std::string, PartSize> parts;
  std::istringstream lines(map);
  std::string line, output;
  std::size_t outColumn = std::string::npos, inColumn = std::string::npos;
  while (std::getline(lines, line)) {
    if (outColumn == std::string::npos) {  // the header: VMA LMA Size Align Out In Symbol
      outColumn = line.find(" Out ");
      inColumn = line.find(" In ");
      if (outColumn != std::string::npos) ++outColumn, ++inColumn;
      continue;
    }
    std::size_t name = line.find_first_not_of(' ', outColumn);
    if (name == outColumn) {
      output = line.substr(name, line.find(' ', name) - name);
      continue;
    }
    if (name != inColumn) continue;  // a symbol
    std::istringstream fields(line);
    std::string vma, lma, size;
    fields >> vma >> lma >> size;
    std::string in = line.substr(name);
    std::string part = in.find("/agent/") != std::string::npos   ? "agent (with aslc's runtime)"
                       : in.find("/chip/") != std::string::npos  ? "chip (start-up, clocks, timer)"
                       : in.find("/board/") != std::string::npos ? "board (drivers, maze API, main)"
                       : in.find("/user/") != std::string::npos  ? "your C code (--lib)"
                       : in.find("libgcc") != std::string::npos  ? "libgcc (division)"
                                                                 : "";
    if (part.empty()) continue;  // the linker's own: counted with the gaps
    std::uint64_t bytes = std::stoull(size, nullptr, 16);
    bool copied = output == ".ram_text" || output == ".data";  // stored in flash, run or used in RAM
    bool flash = output == ".boot2" || output == ".text" || output == ".rodata" || copied;
    bool ram = copied || output == ".bss";
    if (flash) parts[part].flash += bytes;
    if (ram) parts[part].ram += bytes;
  }
  return parts;
}

std::string percent(std::uint64_t part, std::uint64_t whole) {
  std::ostringstream out;
  out.precision(part * 1000 < whole ? 2 : 3);
  out << 100.0 * static_cast<double>(part) / static_cast<double>(whole) << " %";
  return out.str();
}

// "  NAME  FLASH  RAM", in columns.
std::string row(const std::string& name, const std::string& flash, const std::string& ram) {
  auto pad = [](std::size_t width, std::size_t used) { return std::string(used < width ? width - used : 1, ' '); };
  return "  " + name + pad(40, name.size()) + pad(7, flash.size()) + flash + pad(8, ram.size()) + ram + "\n";
}

}  // namespace

void requireFirmwareBoard(const std::string& name) { findBoard(name); }

bool writeFirmwareAgent(const codegen::AgentModel& model, const std::string& agentPath, codegen::OptLevel opt,
                        const fs::path& dir, DiagnosticEngine& diags) {
  std::string object, codegenError;
  if (!generateCode(model, analysis::Target::Rp2040, opt, codegen::OutputKind::Object, object, codegenError)) {
    diags.report(DiagId::CodegenFailed, {}, {codegenError});
    return false;
  }
  fs::path agentDir = dir / "agent";
  std::error_code ec;
  fs::create_directories(agentDir, ec);
  OutputError failure;
  if (!OutputFile::writeWhole((agentDir / "agent.o").string(), object, failure) ||
      !OutputFile::writeWhole((dir / "agent.h").string(), headerText(model, agentPath), failure)) {
    diags.report(DiagId::CannotWrite, {}, {failure.target, failure.reason});
    return false;
  }
  return true;
}

bool linkFirmware(const std::string& name, const std::string& agentName, bool phasePins, const fs::path& dir,
                  LinkedFirmware& out, const std::vector<std::string>& libraries) {
  const FirmwareBoard& board = findBoard(name);
  fs::path mapPath = dir / "firmware.map";
  fs::path elfPath = buildFirmware(board, agentName, phasePins, dir, mapPath, libraries);
  if (elfPath.empty()) return false;
  out.elf = readText(elfPath);
  std::string imageError;
  auto segments = loadSegments(out.elf, imageError);
  if (!segments || !patchBoot2Checksum(out.elf, imageError)) {
    std::cerr << "aslc: error: the linked firmware is not usable: " << imageError << '\n';
    return false;
  }
  // Sizes: flash is what the image stores; RAM what .data and .bss take.
  for (const LoadSegment& s : *segments) {
    if (s.virtualAddress >= 0x20000000 && s.virtualAddress < 0x20000000 + board.ramBytes) out.ramBytes += s.memorySize;
    if (s.fileSize == 0) continue;
    if (s.address < kFlashBase || s.address + s.fileSize > kFlashBase + board.flashBytes) {
      std::cerr << "aslc: error: the linked firmware loads bytes outside flash (at 0x" << std::hex << s.address
                << std::dec << ")\n";
      return false;
    }
    out.flashBytes += s.fileSize;
    out.flashSegments.push_back(s);
  }
  out.map = readText(mapPath);
  return true;
}

int runFirmware(Arguments& args) {
  Request r = parseArguments(args);
  if (r.help) {
    std::cout << kFirmwareHelp << kDiagnosticHelp << kFirmwareExit;
    return kSuccess;
  }
  const FirmwareBoard& board = findBoard(r.board);
  SourceManager sources;
  DiagnosticSink sink(sources, r.diagnostics, false);
  DiagnosticEngine& diags = sink.engine();
  // The outputs first: one that cannot be written is an error before any
  // work is done.
  OutputError error;
  std::optional<OutputFile> image = OutputFile::open(r.output, error), map;
  if (!image) diags.report(DiagId::CannotWrite, {}, {error.target, error.reason});
  if (!r.map.empty()) {
    map = OutputFile::open(r.map, error);
    if (!map) diags.report(DiagId::CannotWrite, {}, {error.target, error.reason});
  }
  TempDir dir;
  std::string where, reason;
  if (image && (r.map.empty() || map) && !dir.create(where, reason)) {
    diags.report(DiagId::TemporaryFolder, {}, {where, reason});
  }
  if (diags.hasErrors()) {
    diags.finish();
    return kErrors;
  }
  Frontend front;
  std::vector<std::string> interfaces = {boardInterface(board.name)};
  interfaces.insert(interfaces.end(), r.interfaces.begin(), r.interfaces.end());
  runFrontend(r.agentPath, interfaces, r.includes, false, analysis::Target::Rp2040, sources, diags, front);
  std::optional<codegen::AgentModel> model;
  if (front.bounds && front.bounds->complete && !diags.hasErrors()) {
    model = codegen::lowerAgent(*front.program, *front.bounds, kAgentName, diags);
  }
  if (model) checkCycleBudgets(*front.bounds, *model, codegen::OptLevel::Os, diags);
  if (model && !diags.hasErrors()) writeFirmwareAgent(*model, r.agentPath, codegen::OptLevel::Os, dir.path(), diags);
  diags.finish();
  if (!model || diags.hasErrors()) return kErrors;

  LinkedFirmware linked;
  if (!linkFirmware(board.name, kAgentName, r.phasePins, dir.path(), linked, r.libraries)) return kToolFailure;
  std::uint64_t flash = linked.flashBytes, ram = linked.ramBytes;
  OutputError failure;
  image->write(endsWith(r.output, ".uf2") ? uf2Image(linked.elf, linked.flashSegments) : linked.elf);
  if (map) map->write(linked.map);
  for (std::optional<OutputFile>* file : {&image, &map}) {
    if (*file && !(*file)->commit(failure)) {
      std::cerr << "aslc: error: " << failure.message() << '\n';
      return kErrors;
    }
  }
  std::cerr << "aslc firmware: " << r.output << " for " << board.name << ": flash " << flash << " bytes ("
            << percent(flash, board.flashBytes) << " of " << (board.flashBytes >> 20) << " MB), static RAM " << ram
            << " bytes (" << percent(ram, board.ramBytes) << " of " << (board.ramBytes >> 10) << " KB)\n";
  auto parts = partSizes(linked.map);
  PartSize rest{flash, ram};
  for (const auto& [part, size] : parts) rest.flash -= size.flash, rest.ram -= size.ram;
  parts["linker (boot2 padding, CRC, alignment)"] = rest;
  std::cerr << row("part", "flash", "RAM");
  for (const auto& [part, size] : parts) std::cerr << row(part, std::to_string(size.flash), std::to_string(size.ram));
  return kSuccess;
}

}  // namespace aslc::driver
