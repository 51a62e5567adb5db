#include "cli/usage_errors.hpp"

#include <algorithm>

#include "core/util/shown_text.hpp"

namespace railcar {

namespace {

bool starts(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

std::string listed(const std::string& set) {  // "{listing,exact}" -> "listing or exact"
  const std::string s = set.size() >= 2 && set.front() == '{' && set.back() == '}' ? set.substr(1, set.size() - 2) : set;
  const size_t last = s.rfind(',');
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) out += s[i] != ',' ? std::string(1, s[i]) : i == last ? " or " : ", ";
  return out;
}

/// CLI11's type name of an option ("INT:COUNT", "M/S:NUMBER", "TEXT:{listing,exact}") as
/// railcar's words: what kind of value, and the placeholder the help text shows.
std::string expected_value(const CLI::Option& opt) {
  const std::string type = opt.get_type_name();
  std::string kind = "a value", shown;
  size_t from = 0;
  while (from <= type.size()) {
    const size_t to = std::min(type.find(':', from), type.size());
    const std::string part = type.substr(from, to - from);
    from = to + 1;
    if (!part.empty() && part.front() == '{') return listed(part);  // IsMember's set
    if (part == "INT" || part == "UINT" || part == "COUNT") kind = "a whole number";
    else if (part == "FLOAT" || part == "NUMBER") kind = "a number";
    if (shown.empty() && !part.empty() && part != "TEXT" && part != "INT" && part != "UINT" && part != "FLOAT")
      shown = part;  // the first name that is not CLI11's own: the help text's placeholder
  }
  return kind + (shown.empty() ? "" : " (" + shown + ")");
}

const CLI::Option* option_named(const CLI::App& command, const std::string& name) {
  try {
    return command.get_option_no_throw(name);
  } catch (const std::exception&) {
    return nullptr;
  }
}

/// "railcar run takes one ASSEMBLY.toml": the command's positional arguments.
std::string positionals_of(const CLI::App& command) {
  std::string list;
  for (const CLI::Option* opt : command.get_options())
    if (opt->get_positional()) list += (list.empty() ? "" : " and ") + std::string("one ") + opt->get_type_name();
  const std::string who = command.get_parent() ? "railcar " + command.get_name() : "railcar";
  return who + (list.empty() ? " takes no argument without an option" : " takes " + list);
}

}  // namespace

void use_railcar_option_defaults(CLI::App& app) {
  // A list option's values are all kept: TakeLast keeps as many values as the option takes.
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
}

const CLI::App& parsed_command(const CLI::App& app) {
  const CLI::App* at = &app;
  while (!at->get_subcommands().empty()) at = at->get_subcommands().back();
  return *at;
}

std::string usage_message(const CLI::ParseError& e, const CLI::App& command) {
  // CLI11's errors carry only their text; each class's text has one known form, read back
  // here into railcar's words. Whatever is echoed from the command line is shown_text.
  const std::string what = e.what();
  // --help and --version are "errors" of CLI11 that only its main-function handler should see.
  if (dynamic_cast<const CLI::CallForHelp*>(&e) || dynamic_cast<const CLI::CallForAllHelp*>(&e))
    return "--help asks for the help text, not for a command to run";
  if (dynamic_cast<const CLI::CallForVersion*>(&e)) return "--version asks for the version, not for a command to run";
  const size_t colon = what.find(": ");
  const std::string name = colon == std::string::npos ? "" : what.substr(0, colon);
  const std::string rest = colon == std::string::npos ? what : what.substr(colon + 2);
  const CLI::Option* opt = name.empty() ? nullptr : option_named(command, name);
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    std::string args = what.substr(what.find("expected: ") == std::string::npos ? 0 : what.find("expected: ") + 10);
    // The caller adds where the options and commands are listed.
    if (starts(args, "-")) return "unknown option '" + shown_text(args) + "'";
    if (!command.get_parent()) return "unknown command '" + shown_text(args) + "'";
    return "unexpected argument '" + shown_text(args) + "' (" + positionals_of(command) + ")";
  }
  if (dynamic_cast<const CLI::ArgumentMismatch*>(&e)) {
    if (opt) return name + ": expected " + expected_value(*opt) + ", got nothing";
    const size_t to = what.find(" arguments to ");  // "Expected exactly N arguments to NAME, got M"
    if (to != std::string::npos) {
      const std::string n = what.substr(to + 14, what.find(',', to) - to - 14);
      return n + ": expected " + what.substr(what.find(' ', 9) + 1, to - what.find(' ', 9) - 1) + " values";
    }
    return name.empty() ? "an option is missing its value" : name + ": expected a value, got nothing";
  }
  if (dynamic_cast<const CLI::ValidationError*>(&e)) {
    // IsMember's "bogus not in {a,b}"; railcar's own validators already say "expected ..., got '...'".
    const size_t in = rest.rfind(" not in {");
    if (in != std::string::npos && rest.back() == '}')
      return name + ": expected " + listed(rest.substr(in + 8)) + ", got '" + shown_text(rest.substr(0, in)) + "'";
    return name + ": " + shown_text(rest);
  }
  if (dynamic_cast<const CLI::ConversionError*>(&e)) {
    if (starts(what, "Could not convert: ")) {  // "Could not convert: NAME = VALUE"
      const std::string item = what.substr(19);
      const size_t eq = item.find(" = ");
      const std::string n = item.substr(0, eq);
      const CLI::Option* o = option_named(command, n);
      const std::string value = eq == std::string::npos ? "" : item.substr(eq + 3);
      return n + ": expected " + (o ? expected_value(*o) : "a value of its kind") + ", got '" + shown_text(value) + "'";
    }
    if (rest == "too many inputs for a flag") return name + ": a flag, it takes no value";
    if (rest == "Should be true/false or a number") return name + ": a flag, it takes no value (or true/false)";
    return shown_text(what);
  }
  if (dynamic_cast<const CLI::RequiredError*>(&e)) {
    if (starts(what, "A subcommand")) return "a command is needed (run, sweep, rerun, ...)";
    const size_t is = what.rfind(" is required");
    const std::string n = is == std::string::npos ? what : what.substr(0, is);
    const CLI::Option* o = option_named(command, n);
    if (o && o->get_positional()) return "missing " + o->get_type_name() + " (" + positionals_of(command) + ")";
    return n + " is needed: expected " + (o ? expected_value(*o) : "a value");
  }
  if (dynamic_cast<const CLI::RequiresError*>(&e)) {
    const size_t at = what.find(" requires ");
    if (at != std::string::npos) return what.substr(0, at) + " needs " + what.substr(at + 10) + " too";
  }
  if (dynamic_cast<const CLI::ExcludesError*>(&e)) {
    const size_t at = what.find(" excludes ");
    if (at != std::string::npos) return what.substr(0, at) + " and " + what.substr(at + 10) + " cannot be given together";
  }
  return "the command line does not parse: " + shown_text(what);
}

}  // namespace railcar
