// A small JSON reader and writer for the files aslc's runs exchange (the
// harness' statistics, the emulator's phase counts, the maze result).
#pragma once

#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace aslc::driver {

struct Json {
  struct Member;
  using Array = std::vector<Json>;
  // Members in the order they were read or added.
  using Object = std::vector<Member>;
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> value;

  // The member `key` of an object, or null.
  const Json* find(std::string_view key) const;
  std::optional<double> number(std::string_view key) const;
  // Adds or replaces a member (this must be an object).
  void set(std::string key, Json member);
};

// A member of an object. A struct of its own, defined once Json is
// complete: a std::pair<std::string, Json> in Json's own definition needs
// Json complete already (clang rejects it).
struct Json::Member {
  std::string name;
  Json value;
};

// Null if `text` is not one JSON value.
std::optional<Json> parseJson(std::string_view text);
// Numbers with no fraction print as integers.
// Indented by `indent`; on one line, with no spaces, if it is negative.
void writeJson(std::ostream& out, const Json& json, int indent = 0);

}  // namespace aslc::driver
