#include "frontend/Directives.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>

#include "frontend/Parser.h"
#include "support/FileLoader.h"

namespace aslc {

namespace {

using namespace ast;
namespace fs = std::filesystem;

using Namespace = std::optional<std::string>;  // none: Jason's default namespace

// Jason's ASSyntax keywords: in the default namespace wherever they occur.
bool isKeyword(const Literal& l) {
  static constexpr std::pair<std::string_view, std::size_t> kKeywords[] = {
      {"atomic", 0}, {"breakpoint", 0}, {"all_unifs", 0}, {"default", 0}, {"this_ns", 0},
      {"source", 1}, {"self", 0},       {"percept", 0},   {"tell", 0},    {"untell", 0},
      {"achieve", 0}, {"unachieve", 0}, {"askOne", 0},    {"askAll", 0},  {"askHow", 0},
      {"tellHow", 0}, {"untellHow", 0}};
  return std::any_of(std::begin(kKeywords), std::end(kKeywords),
                     [&](const auto& k) { return k.first == l.functor && k.second == l.arity(); });
}

// Gives the literals of one item their namespaces, as as2j's literal()
// does: a literal takes the namespace the parser is in (`current`), but
// inside a structure's arguments or annotations, a list, or an operand of
// a relation the parser is in the default one; `::b` and `this_ns::b` are
// in the current namespace, `default::b` in the default one; a namespace
// declared local in this file stands for its unique name.
class NamespaceResolver {
 public:
  NamespaceResolver(Namespace current, const std::map<std::string, std::string>& locals)
      : current_(std::move(current)), locals_(locals) {}

  void plan(Plan& p, bool top) {
    if (p.label) inside(*p.label);
    literalOrVariable(*p.trigger.literal, top);
    if (p.context) term(*p.context, top);
    if (p.goalCondition) term(*p.goalCondition, top);
    if (p.body) body(*p.body, top);
    for (Plan& sub : p.subPlans) plan(sub, top);
  }

  void term(Term& t, bool top) {
    switch (t.kind) {
      case TermKind::Literal: literal(*t.as<Literal>(), top); return;
      case TermKind::List: {
        auto& l = *t.as<List>();
        for (TermPtr& e : l.elements) argument(*e);
        if (l.tail) term(*l.tail, false);
        return;
      }
      case TermKind::Binary: {
        auto& b = *t.as<Binary>();
        bool operandTop = top && !isRelation(b.op);
        term(*b.lhs, operandTop);
        term(*b.rhs, operandTop);
        return;
      }
      case TermKind::Unary: term(*t.as<Unary>()->operand, top); return;
      case TermKind::PlanTerm: plan(t.as<PlanTerm>()->plan, top); return;
      case TermKind::BodyTerm: body(t.as<BodyTerm>()->body, top); return;
      case TermKind::RuleTerm: {
        auto& r = *t.as<RuleTerm>();
        term(*r.head, top);
        term(*r.body, top);
        return;
      }
      case TermKind::Variable:
      case TermKind::Number:
      case TermKind::String: return;
    }
  }

 private:
  void literalOrVariable(Term& t, bool top) {
    if (auto* l = t.as<Literal>()) literal(*l, top);
  }

  void body(Body& b, bool top) {
    for (Formula& f : b.formulas) formula(f, top);
  }

  void formula(Formula& f, bool top) {
    if (f.term) term(*f.term, top);
    for (ConditionalBody& branch : f.branches) {
      term(*branch.condition, top);
      body(branch.body, top);
    }
    if (f.elseBody) body(*f.elseBody, top);
    for (Formula& operand : f.operands) formula(operand, top);
  }

  void inside(Literal& l) {
    for (TermPtr& a : l.args) argument(*a);
    for (TermPtr& a : l.annotations) argument(*a);
    if (l.annotationsTail) term(*l.annotationsTail, false);
  }

  // An argument, annotation or list element: Jason's term() reads the atom
  // `this_ns` there as the current namespace's name (`default` for the
  // default one).
  void argument(Term& t) {
    auto* l = t.as<Literal>();
    if (l && l->functorKind == FunctorKind::Atom && l->functor == "this_ns" && l->args.empty() && !l->hasAnnotations &&
        !l->nameSpace && !l->strongNegation) {
      l->functor = current_.value_or("default");
      return;
    }
    term(t, false);
  }

  void literal(Literal& l, bool top) {
    inside(l);
    if (l.functorKind == FunctorKind::True || l.functorKind == FunctorKind::False) return;
    // A variable's namespace is the profile check's business; internal
    // actions and functions (dotted names) have none in Jason.
    if (l.namespaceIsVariable || l.functorKind == FunctorKind::Variable) return;
    if (l.functorKind == FunctorKind::Atom && l.functor.find('.') != std::string::npos) return;
    Namespace ns;
    if (!l.nameSpace) {
      ns = top ? current_ : std::nullopt;
    } else if (l.nameSpace->empty() || *l.nameSpace == "this_ns") {
      ns = current_;
    } else if (*l.nameSpace != "default") {
      ns = *l.nameSpace;
    }
    if (isKeyword(l)) ns.reset();
    if (ns) {
      if (auto it = locals_.find(*ns); it != locals_.end()) ns = it->second;
    }
    l.nameSpace = std::move(ns);
  }

  Namespace current_;
  const std::map<std::string, std::string>& locals_;
};

// The folders a project file lists: `asl-path: a, "b"` to the end of the line
// (JaCaMo) or `aslSourcePath: "a"; "b";` (Jason), for every such entry.
std::vector<std::string> sourcePathEntries(const std::string& text, bool jacamo) {
  const std::string key = jacamo ? "asl-path" : "aslSourcePath";
  auto isSpace = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  std::vector<std::string> entries;
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at)) {
    size_t i = at + key.size();
    at = i;
    while (i < text.size() && isSpace(text[i])) ++i;
    if (i >= text.size() || text[i] != ':') continue;
    ++i;
    while (i < text.size()) {
      while (i < text.size() && (jacamo ? text[i] == ' ' || text[i] == '\t' || text[i] == ',' || text[i] == '\r'
                                        : isSpace(text[i]) || text[i] == ';')) {
        ++i;
      }
      if (i >= text.size() || text[i] == '\n') break;
      size_t begin = i;
      if (text[i] == '"') {
        size_t close = text.find('"', i + 1);
        if (close == std::string::npos || (jacamo && text.find('\n', i) < close)) break;
        entries.push_back(text.substr(begin + 1, close - begin - 1));
        i = close + 1;
      } else if (jacamo) {
        while (i < text.size() && !isSpace(text[i]) && text[i] != ',' && text[i] != '"') ++i;
        entries.push_back(text.substr(begin, i - begin));
      } else {
        break;  // Jason lists quoted folders only
      }
    }
  }
  std::erase(entries, std::string());
  return entries;
}

// The source path of the Jason or JaCaMo project the agent file is part of:
// the nearest folder above it (or its own) with a JaCaMo project (.jcm:
// the project folder, src/agt and src/agt/inc, as JaCaMo's defaults, then
// its `asl-path:` entries) or a Jason project (.mas2j: the project folder,
// then its `aslSourcePath:` entries). Empty outside a project.
std::vector<fs::path> projectSourcePath(const std::string& agentFile) {
  std::error_code ec;
  fs::path folder = fs::absolute(agentFile, ec).parent_path();
  for (int levels = 0; !ec && !folder.empty() && levels < 16; ++levels, folder = folder.parent_path()) {
    for (const fs::directory_entry& entry : fs::directory_iterator(folder, ec)) {
      std::string ext = entry.path().extension().string();
      if ((ext != ".jcm" && ext != ".mas2j") || !entry.is_regular_file(ec)) continue;
      std::vector<fs::path> paths{folder};
      if (ext == ".jcm") paths.insert(paths.end(), {folder / "src/agt", folder / "src/agt/inc"});
      std::ifstream in(entry.path());
      std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
      for (const std::string& p : sourcePathEntries(text, ext == ".jcm")) paths.push_back((folder / p).lexically_normal());
      return paths;
    }
    if (folder == folder.root_path()) break;
  }
  return {};
}

// The name of an atom written as a directive's argument, if it is one.
std::optional<std::string> atomName(const Term& t) {
  const auto* l = t.as<Literal>();
  if (!l || l->functorKind != FunctorKind::Atom || !l->args.empty() || l->hasAnnotations || l->nameSpace ||
      l->strongNegation) {
    return std::nullopt;
  }
  return l->functor;
}

class Processor {
 public:
  Processor(const IncludeSearch& search, SourceManager& sources, DiagnosticEngine& diags, std::vector<FileId>& files)
      : search_(search), sources_(sources), diags_(diags), files_(files) {}

  Agent run(Agent& main) {
    out_.file = main.file;
    project_ = projectSourcePath(sources_.name(main.file));
    chain_.push_back({main.file, {}, canonical(sources_.name(main.file))});
    process(main, std::nullopt);
    return std::move(out_);
  }

 private:
  // One file being read: the namespace the parser is in, the namespaces
  // declared local here, and for each open `{ begin ... }` the namespace
  // to go back to at its `{ end }` (none for a begin that is kept).
  struct FileScope {
    Namespace current;
    std::map<std::string, std::string> locals;
    std::vector<std::optional<Namespace>> open;
  };

  // A file on the include chain and where it was included.
  struct Inclusion {
    FileId file;
    SourceRange includedAt;
    std::string canonicalPath;
  };

  enum class Kind { Directive, Belief, Rule, InitialGoal, Plan };

  static std::string canonical(const std::string& path) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(path, ec);
    return ec ? path : p.string();
  }

  void process(Agent& in, Namespace ns) {
    std::vector<std::tuple<std::uint32_t, Kind, std::size_t>> items;
    for (std::size_t i = 0; i < in.directives.size(); ++i) items.emplace_back(in.directives[i].order, Kind::Directive, i);
    for (std::size_t i = 0; i < in.beliefs.size(); ++i) items.emplace_back(in.beliefs[i].order, Kind::Belief, i);
    for (std::size_t i = 0; i < in.rules.size(); ++i) items.emplace_back(in.rules[i].order, Kind::Rule, i);
    for (std::size_t i = 0; i < in.initialGoals.size(); ++i) items.emplace_back(in.initialGoals[i].order, Kind::InitialGoal, i);
    for (std::size_t i = 0; i < in.plans.size(); ++i) items.emplace_back(in.plans[i].order, Kind::Plan, i);
    std::sort(items.begin(), items.end());

    FileScope scope{std::move(ns), {}, {}};
    for (const auto& [order, kind, i] : items) {
      NamespaceResolver resolve(scope.current, scope.locals);
      switch (kind) {
        case Kind::Directive: directive(in.directives[i], scope); break;
        case Kind::Belief:
          resolve.term(*in.beliefs[i].literal, true);
          add(out_.beliefs, std::move(in.beliefs[i]));
          break;
        case Kind::Rule:
          resolve.term(*in.rules[i].head, true);
          resolve.term(*in.rules[i].body, true);
          add(out_.rules, std::move(in.rules[i]));
          break;
        case Kind::InitialGoal:
          resolve.term(*in.initialGoals[i].literal, true);
          add(out_.initialGoals, std::move(in.initialGoals[i]));
          break;
        case Kind::Plan:
          resolve.plan(in.plans[i], true);
          add(out_.plans, std::move(in.plans[i]));
          break;
      }
    }
  }

  template <typename Item>
  void add(std::vector<Item>& into, Item&& item) {
    item.order = order_++;
    into.push_back(std::move(item));
  }

  void directive(Directive& d, FileScope& scope) {
    const Literal* call = d.literal ? d.literal->as<Literal>() : nullptr;
    std::string_view name = call ? std::string_view(call->functor) : std::string_view();
    switch (d.kind) {
      case DirectiveKind::Begin:
        if (name == "namespace") {
          scope.open.push_back(scope.current);
          if (auto ns = namespaceDirective(*call, scope)) scope.current = *ns;
        } else {
          scope.open.push_back(std::nullopt);  // not ours: the profile check names it
          add(out_.directives, std::move(d));
        }
        return;
      case DirectiveKind::End:
        if (scope.open.empty()) return;  // reported by the parser
        if (scope.open.back()) {
          scope.current = *scope.open.back();
        } else {
          add(out_.directives, std::move(d));
        }
        scope.open.pop_back();
        return;
      case DirectiveKind::Simple:
        if (name == "include") {
          include(d, *call, scope);
        } else if (name == "namespace") {
          namespaceDirective(*call, scope);  // declares a namespace local, changes nothing else
        } else {
          add(out_.directives, std::move(d));
        }
        return;
    }
  }

  // `namespace(ns)`, `namespace(ns, local)`, `namespace(ns, global)`: the
  // namespace it names (its unique name if it is local), none if malformed.
  Namespace namespaceDirective(const Literal& call, FileScope& scope) {
    std::optional<std::string> ns = call.args.empty() ? std::nullopt : atomName(*call.args[0]);
    if (!ns || call.args.size() > 2) {
      diags_.report(DiagId::InvalidDirective, call.range,
                    {"expected '{ begin namespace(name) }', '{ begin namespace(name, local) }' or "
                     "'{ begin namespace(name, global) }'"});
      return std::nullopt;
    }
    if (call.args.size() == 1) return ns;  // local if declared so before, as in Jason
    std::optional<std::string> type = atomName(*call.args[1]);
    if (type != "local" && type != "global") {
      diags_.report(DiagId::InvalidDirective, call.args[1]->range,
                    {"the second argument of 'namespace' must be 'local' or 'global'"});
      return std::nullopt;
    }
    if (*type == "global") {
      scope.locals.erase(*ns);
      return ns;
    }
    // Jason's NameSpace.addLocalNS: `#` and a number no other name has.
    auto [it, added] = scope.locals.emplace(*ns, std::string());
    if (added) it->second = "#" + std::to_string(++uniqueIds_) + *ns;
    return it->second;
  }

  // The templates every JaCaMo project's agents include (`$jacamoJar/
  // templates/common-cartago.asl`, Moise's `org-obedient.asl`, ...): their
  // plans react only to goals and beliefs that JaCaMo's launcher and
  // organisation artifacts give an agent.
  static bool isInfrastructureTemplate(std::string_view path) {
    for (std::string_view package : {"$jacamoJar/templates/", "$jacamo/templates/", "$moiseJar/asl/", "$moise/asl/"}) {
      if (path.starts_with(package)) return true;
    }
    return false;
  }

  void include(const Directive& d, const Literal& call, FileScope& scope) {
    const auto* file = call.args.empty() ? nullptr : call.args[0]->as<String>();
    if (!file || call.args.size() > 2) {
      diags_.report(DiagId::InvalidDirective, call.range,
                    {"expected '{ include(\"file.asl\") }' or '{ include(\"file.asl\", namespace) }'"});
      return;
    }
    Namespace ns = scope.current;
    if (call.args.size() == 2) {
      if (call.args[1]->kind == TermKind::Variable) {
        ns = "ns" + std::to_string(++uniqueIds_);  // Jason's Include: a new namespace
      } else if (auto name = atomName(*call.args[1])) {
        ns = *name;
      } else {
        diags_.report(DiagId::InvalidDirective, call.args[1]->range,
                      {"the namespace of an include must be an atom or a variable"});
        return;
      }
    }
    std::string requested = file->value;
    std::replace(requested.begin(), requested.end(), '\\', '/');
    std::vector<std::string> searched;
    std::optional<std::string> path = resolve(requested, searched);
    if (!path && isInfrastructureTemplate(requested)) {
      auto report = diags_.report(DiagId::InfrastructureLeftOut, file->range, {requested});
      report.note({}, "the agent compiles as if the include were empty; a copy of the file in an -I folder is compiled instead");
      chainNotes(report);
      return;
    }
    if (!path) {
      auto report = diags_.report(DiagId::IncludeNotFound, file->range, {requested});
      if (!requested.empty() && requested[0] == '$') {
        report.note({}, "a path that starts with '$' names a file inside a Jason or JaCaMo package (a jar); aslc "
                        "looks for the rest of the path in the -I folders");
      }
      std::string where;
      for (const std::string& s : searched) where += (where.empty() ? "" : ", ") + s;
      if (!where.empty()) report.note({}, "looked in: " + where);
      chainNotes(report);
      return;
    }
    std::string canonicalPath = canonical(*path);
    auto cycle = std::find_if(chain_.begin(), chain_.end(),
                              [&](const Inclusion& i) { return i.canonicalPath == canonicalPath; });
    if (cycle != chain_.end()) {
      auto report = diags_.report(DiagId::IncludeCycle, file->range, {sources_.name(cycle->file)});
      for (auto it = cycle + 1; it != chain_.end(); ++it) {
        report.note(it->includedAt, "'" + sources_.name((it - 1)->file) + "' includes '" + sources_.name(it->file) +
                                        "' here");
      }
      return;
    }
    std::optional<FileId> id = loadFile(*path, sources_, diags_, file->range);
    if (!id) return;
    files_.push_back(*id);
    std::unique_ptr<Agent> included = parseAgent(*id, sources_, diags_);
    chain_.push_back({*id, d.range, canonicalPath});
    process(*included, std::move(ns));
    chain_.pop_back();
  }

  // Notes from the innermost include out: where each file on the chain was
  // included.
  void chainNotes(DiagnosticEngine::Builder& report) const {
    for (std::size_t i = chain_.size(); i-- > 1;) {
      report.note(chain_[i].includedAt, "'" + sources_.name(chain_[i].file) + "' is included here");
    }
  }

  // Jason's order, less what a microcontroller's toolchain has no use for
  // (jars, URLs): the including file's folder, the -I folders, the
  // project's source path, then the current folder (where Jason looks
  // first).
  std::optional<std::string> resolve(const std::string& requested, std::vector<std::string>& searched) const {
    std::error_code ec;
    if (requested.empty()) return std::nullopt;
    fs::path wanted(requested);
    std::vector<fs::path> folders;
    if (requested[0] == '$') {
      // `$jasonJar/dir/f.asl`: dir/f.asl inside a package, which only the
      // source path can stand for.
      std::size_t slash = requested.find('/');
      if (slash == std::string::npos) return std::nullopt;
      wanted = requested.substr(slash + 1);
      for (const std::string& dir : search_.sourcePath) folders.emplace_back(dir);
    } else if (wanted.is_absolute()) {
      folders.emplace_back();
    } else {
      fs::path from = fs::path(sources_.name(chain_.back().file)).parent_path();
      folders.push_back(from.empty() ? fs::path(".") : from);
      for (const std::string& dir : search_.sourcePath) folders.emplace_back(dir);
      folders.insert(folders.end(), project_.begin(), project_.end());
      folders.emplace_back(".");
    }
    for (const fs::path& folder : folders) {
      fs::path candidate = folder.empty() ? wanted : (folder / wanted).lexically_normal();
      std::string shown = folder.empty() ? candidate.string() : folder.string();
      if (std::find(searched.begin(), searched.end(), shown) == searched.end()) searched.push_back(shown);
      if (fs::is_regular_file(candidate, ec)) return candidate.string();
    }
    return std::nullopt;
  }

  const IncludeSearch& search_;
  SourceManager& sources_;
  DiagnosticEngine& diags_;
  std::vector<FileId>& files_;
  Agent out_;
  std::uint32_t order_ = 0;
  unsigned uniqueIds_ = 0;  // Jason's NameSpace counter
  std::vector<Inclusion> chain_;
  std::vector<fs::path> project_;  // the project's source path
};

}  // namespace

void applyDirectives(Agent& agent, const IncludeSearch& search, SourceManager& sources, DiagnosticEngine& diags,
                     std::vector<FileId>& files) {
  agent = Processor(search, sources, diags, files).run(agent);
}

}  // namespace aslc
