// A small reference implementation of the left-hand-rule walk on a maze file
// (docs/maze.md, "The maze file format"), written from the spec and independent of
// aslc's simulation, so the tests compare two separate readings of the spec.
//
//   left_hand_walk MAZE.txt                        prints the walk as [[r,c],...]
//   left_hand_walk MAZE.txt --check SUMMARY.json   compares with aslc's summary
//
// The walk: from S (facing along its one segment), follow the line through
// plain points (a '+' with exactly two segments in a straight line) to the
// next intersection; record it; at G stop; else turn left if there is a line,
// else straight, else right, else back. Exit status: 0 ok (or the summary
// matches: path, reached_goal and the count of each maze action), 1 the
// summary differs, 2 bad usage, bad maze or unreadable file, 3 (printing) the
// walk does not reach G within the step limit.
#include <algorithm>
#include <array>
#include <cctype>
#include <cstdlib>
#include <map>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Pos {
  int r = 0, c = 0;
  bool operator==(const Pos&) const = default;
};

// Headings in clockwise order, so left is (h + 3) % 4 and right (h + 1) % 4.
enum Heading { North, East, South, West };
constexpr std::array<int, 4> dr{-1, 0, 1, 0};
constexpr std::array<int, 4> dc{0, 1, 0, -1};

constexpr int kStepLimit = 100000;  // a maze with a loop must not hang the test

[[noreturn]] void fail(const std::string& message) {
  std::cerr << "left_hand_walk: " << message << "\n";
  std::exit(2);
}

bool isNode(char ch) { return ch == 'S' || ch == 'G' || ch == '+'; }

class Maze {
 public:
  explicit Maze(std::vector<std::string> lines) : grid_(std::move(lines)) {
    std::optional<Pos> s, g;
    for (int r = 0; r < rows(); ++r)
      for (int c = 0; c < static_cast<int>(grid_[r].size()); ++c) {
        char ch = at({r, c});
        std::string where = std::to_string(r + 1) + ":" + std::to_string(c + 1);
        if (ch == 'S' || ch == 'G') {
          std::optional<Pos>& slot = ch == 'S' ? s : g;
          if (slot) fail(where + ": a second '" + std::string(1, ch) + "'");
          slot = Pos{r, c};
        } else if (ch == '-' || ch == '|') {
          // Every run must end in nodes at both ends.
          bool horizontal = ch == '-';
          Pos a{r, c}, b{r, c};
          int h1 = horizontal ? West : North, h2 = horizontal ? East : South;
          while (at(a) == ch) a = step(a, h1);
          while (at(b) == ch) b = step(b, h2);
          if (!isNode(at(a)) || !isNode(at(b))) fail(where + ": a segment that does not end in nodes");
        } else if (ch != '+' && ch != ' ') {
          fail(where + ": unknown character '" + std::string(1, ch) + "'");
        }
      }
    if (!s) fail("no 'S'");
    if (!g) fail("no 'G'");
    start_ = *s;
    goal_ = *g;
    if (exits(start_) != 1) fail("'S' must have exactly one segment");
  }

  Pos start() const { return start_; }
  Pos goal() const { return goal_; }

  // A space outside the text: lines may have different lengths.
  char at(Pos p) const {
    if (p.r < 0 || p.r >= rows() || p.c < 0 || p.c >= static_cast<int>(grid_[p.r].size())) return ' ';
    return grid_[p.r][p.c];
  }

  // Does a segment leave node p in heading h? (Two adjacent nodes are not joined.)
  bool hasLine(Pos p, int h) const { return at(step(p, h)) == (h == East || h == West ? '-' : '|'); }

  int exits(Pos p) const {
    int n = 0;
    for (int h = 0; h < 4; ++h) n += hasLine(p, h);
    return n;
  }

  // S and G always stop the robot; a '+' with exactly two opposite segments does not.
  bool isIntersection(Pos p) const {
    if (at(p) != '+') return true;
    bool ns = hasLine(p, North) && hasLine(p, South), ew = hasLine(p, East) && hasLine(p, West);
    return !(exits(p) == 2 && (ns || ew));
  }

  // Drive from node p in heading h over the segment and through plain points.
  Pos follow(Pos p, int h) const {
    do {
      p = step(p, h);
      while (!isNode(at(p))) p = step(p, h);
    } while (!isIntersection(p));
    return p;
  }

  static Pos step(Pos p, int h) { return {p.r + dr[h], p.c + dc[h]}; }

 private:
  int rows() const { return static_cast<int>(grid_.size()); }
  std::vector<std::string> grid_;
  Pos start_, goal_;
};

// The actions the paper's agent (examples/maze/maze.asl) calls on this walk.
constexpr std::array<const char*, 7> kActions{"follow_segment", "check_situation", "turn_left", "forward",
                                              "turn_right", "rotate_180", "stop"};

struct Walk {
  std::vector<Pos> path;
  bool reachedGoal = false;
  std::map<std::string, int> actions;
};

Walk leftHandWalk(const Maze& maze) {
  Walk walk;
  Pos p = maze.start();
  int h = 0;
  while (!maze.hasLine(p, h)) ++h;  // S has exactly one segment
  walk.path.push_back(p);
  // The robot starts on the segment, not at an intersection: the agent's
  // first action is follow_segment; then check_situation at every stop.
  for (int steps = 0; steps < kStepLimit; ++steps) {
    p = maze.follow(p, h);
    walk.path.push_back(p);
    ++walk.actions["follow_segment"];
    ++walk.actions["check_situation"];
    if (p == maze.goal()) {
      walk.reachedGoal = true;
      ++walk.actions["stop"];
      break;
    }
    int left = (h + 3) % 4, right = (h + 1) % 4;
    if (maze.hasLine(p, left)) {
      h = left;
      ++walk.actions["turn_left"];
    } else if (maze.hasLine(p, h)) {
      ++walk.actions["forward"];
    } else if (maze.hasLine(p, right)) {
      h = right;
      ++walk.actions["turn_right"];
    } else {
      h = (h + 2) % 4;  // the line we came on is always there
      ++walk.actions["rotate_180"];
    }
  }
  return walk;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<std::string> splitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  std::istringstream in(text);
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

std::string show(Pos p) { return "[" + std::to_string(p.r) + "," + std::to_string(p.c) + "]"; }

std::string show(const std::vector<Pos>& path) {
  std::string s = "[";
  for (size_t i = 0; i < path.size(); ++i) s += (i ? "," : "") + show(path[i]);
  return s + "]";
}

// Just enough JSON for the summary: the value of "path" ([[r,c],...]) and
// of "reached_goal". The first occurrence of each key wins.
class SummaryReader {
 public:
  explicit SummaryReader(std::string text) : text_(std::move(text)) {}

  std::optional<std::vector<Pos>> path() {
    if (!seek("path")) return std::nullopt;
    std::vector<Pos> path;
    if (!eat('[')) return std::nullopt;
    if (eat(']')) return path;
    do {
      Pos p;
      if (!eat('[') || !number(p.r) || !eat(',') || !number(p.c) || !eat(']')) return std::nullopt;
      path.push_back(p);
    } while (eat(','));
    if (!eat(']')) return std::nullopt;
    return path;
  }

  // The count of one action in the "actions" object; an action that is not
  // listed counts 0. Nullopt: no "actions" object, or a count is not a number.
  std::optional<int> actionCount(const std::string& name) {
    if (!seek("actions") || !eat('{')) return std::nullopt;
    size_t end = text_.find('}', i_);
    size_t k = text_.find("\"" + name + "\"", i_);
    if (k == std::string::npos || k > end) return 0;
    i_ = k + name.size() + 2;
    int n = 0;
    if (!eat(':') || !number(n)) return std::nullopt;
    return n;
  }

  std::optional<bool> reachedGoal() {
    if (!seek("reached_goal")) return std::nullopt;
    skipSpace();
    if (text_.compare(i_, 4, "true") == 0) return true;
    if (text_.compare(i_, 5, "false") == 0) return false;
    return std::nullopt;
  }

 private:
  bool seek(const std::string& key) {
    size_t k = text_.find("\"" + key + "\"");
    if (k == std::string::npos) return false;
    i_ = k + key.size() + 2;
    return eat(':');
  }
  void skipSpace() {
    while (i_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[i_]))) ++i_;
  }
  bool eat(char ch) {
    skipSpace();
    if (i_ < text_.size() && text_[i_] == ch) {
      ++i_;
      return true;
    }
    return false;
  }
  bool number(int& out) {
    skipSpace();
    size_t begin = i_;
    if (i_ < text_.size() && text_[i_] == '-') ++i_;
    while (i_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[i_]))) ++i_;
    if (i_ == begin) return false;
    out = std::stoi(text_.substr(begin, i_ - begin));
    return true;
  }
  std::string text_;
  size_t i_ = 0;
};

int check(const Walk& expected, const std::string& summaryFile) {
  SummaryReader reader(readFile(summaryFile));
  std::optional<bool> reached = reader.reachedGoal();
  std::optional<std::vector<Pos>> actual = reader.path();
  if (!reached || !actual) {
    std::cout << "FAIL: " << summaryFile << " has no readable " << (!reached ? "\"reached_goal\"" : "\"path\"") << "\n";
    return 1;
  }
  int status = 0;
  if (*reached != expected.reachedGoal) {
    std::cout << "FAIL: reached_goal is " << (*reached ? "true" : "false") << ", expected "
              << (expected.reachedGoal ? "true" : "false") << "\n";
    status = 1;
  }
  const std::vector<Pos>& want = expected.path;
  size_t n = std::min(want.size(), actual->size());
  size_t i = 0;
  while (i < n && want[i] == (*actual)[i]) ++i;
  if (i < n || want.size() != actual->size()) {
    std::cout << "FAIL: the path differs at step " << i << " (0 is S): ";
    if (i < n) std::cout << "expected " << show(want[i]) << ", got " << show((*actual)[i]) << "\n";
    else if (i < want.size()) std::cout << "the summary's path ends there; expected next " << show(want[i]) << "\n";
    else std::cout << "expected the path to end there; the summary goes on to " << show((*actual)[i]) << "\n";
    if (i > 0) std::cout << "  last common step: " << show(want[i - 1]) << "\n";
    std::cout << "  expected (" << want.size() << " steps): " << show(want) << "\n";
    std::cout << "  actual   (" << actual->size() << " steps): " << show(*actual) << "\n";
    status = 1;
  }
  // The walk also fixes how often the agent calls each action.
  for (const char* name : kActions) {
    std::optional<int> count = reader.actionCount(name);
    int want_count = expected.actions.count(name) ? expected.actions.at(name) : 0;
    if (!count) {
      std::cout << "FAIL: " << summaryFile << " has no readable \"actions\" count for " << name << "\n";
      status = 1;
    } else if (*count != want_count) {
      std::cout << "FAIL: actions." << name << " is " << *count << ", expected " << want_count << "\n";
      status = 1;
    }
  }
  if (status == 0) std::cout << "ok: " << want.size() << " intersections, reached_goal " << (*reached ? "true" : "false") << "\n";
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (!(args.size() == 1 || (args.size() == 3 && args[1] == "--check"))) {
    std::cerr << "usage: left_hand_walk MAZE.txt [--check SUMMARY.json]\n";
    return 2;
  }
  Maze maze(splitLines(readFile(args[0])));
  Walk walk = leftHandWalk(maze);
  if (args.size() == 3) return check(walk, args[2]);
  std::cout << show(walk.path) << "\n";
  if (!walk.reachedGoal) {
    std::cerr << "left_hand_walk: the goal is not reached within " << kStepLimit << " steps\n";
    return 3;
  }
  return 0;
}
