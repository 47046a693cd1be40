#include "cli/list_command.hpp"

#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "control/plugin.hpp"
#include "core/config_error.hpp"
#include "io/json_writer.hpp"
#include "scenario/sections.hpp"

namespace formsim::cli {

namespace {

const char* typeName(ParamType t) {
  switch (t) {
    case ParamType::kNumber:
      return "number";
    case ParamType::kInteger:
      return "integer";
    case ParamType::kBool:
      return "bool";
    case ParamType::kString:
      return "string";
    case ParamType::kVector:
      return "vector";
    case ParamType::kPoints:
      return "points";
  }
  return "";
}

void jsonParam(JsonWriter& w, const ParamSpec& p) {
  w.beginObject();
  w.key("name").string(p.name);
  w.key("type").string(typeName(p.def.type));
  w.key("unit").string(p.unit);
  w.key("default").string(p.defaultText());
  w.key("range").string(p.rangeText());
  w.key("required").boolean(p.required);
  w.key("meaning").string(p.description);
  w.endObject();
}

std::string json(const std::vector<SectionInfo>& sections) {
  JsonWriter w;
  w.beginArray();
  for (const SectionInfo& s : sections) {
    w.beginObject();
    w.key("name").string(s.name);
    w.key("key").string(s.key);
    w.key("description").string(s.description);
    w.key("params").beginArray();
    for (const ParamSpec& p : s.params) jsonParam(w, p);
    w.endArray();
    w.endObject();
  }
  w.endArray();
  return w.take() + "\n";
}

std::string cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

std::string markdown(const std::vector<SectionInfo>& sections) {
  std::ostringstream os;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    const SectionInfo& s = sections[i];
    if (sections.size() > 1)
      os << (i ? "\n" : "") << "`" << s.name << "` — " << s.description << "\n\n";
    os << "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n";
    for (const ParamSpec& p : s.params)
      os << "| `" << p.name << "` | " << cell(p.unit) << " | " << cell(p.defaultText()) << " | "
         << cell(p.rangeText()) << " | " << cell(p.description) << " |\n";
  }
  return os.str();
}

std::string text(const std::vector<SectionInfo>& sections) {
  std::ostringstream os;
  char line[512];
  for (const SectionInfo& s : sections) {
    os << s.name << " - " << s.description << " (" << s.key << ")\n";
    for (const ParamSpec& p : s.params) {
      std::snprintf(line, sizeof line, "    %-26s %-10s default %-12s %-22s %s\n", p.name.c_str(),
                    p.unit.empty() ? "-" : p.unit.c_str(), p.defaultText().c_str(),
                    p.rangeText().c_str(), p.description.c_str());
      os << line;
    }
  }
  return os.str();
}

}  // namespace

std::string formatSections(const std::vector<SectionInfo>& sections, ListFormat format) {
  switch (format) {
    case ListFormat::kJson:
      return json(sections);
    case ListFormat::kMarkdown:
      return markdown(sections);
    case ListFormat::kText:
      break;
  }
  return text(sections);
}

void addListCommand(CLI::App& app) {
  struct Args {
    std::string what;
    std::vector<std::string> plugins;
    bool json = false, markdown = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* list =
      app.add_subcommand("list", "List a section's parameters (controllers, amcl, ...)");
  list->add_option("what", args->what, "what to list")
      ->required()
      ->check(CLI::IsMember(listSections()));
  list->add_option("--plugin", args->plugins, "also load this controller plugin (repeatable)");
  auto* j = list->add_flag("--json", args->json, "print JSON");
  list->add_flag("--markdown", args->markdown, "print markdown tables (as in docs/)")->excludes(j);
  list->callback([args] {
    setExitCode(guarded([&] {
      ControllerRegistry registry = builtinControllers();
      for (const std::string& p : args->plugins) {
        try {
          loadControllerPlugin(p, registry);
        } catch (const std::runtime_error& e) {
          throw ConfigError("--plugin", 0, "", e.what());
        }
      }
      const ListFormat f = args->json       ? ListFormat::kJson
                           : args->markdown ? ListFormat::kMarkdown
                                            : ListFormat::kText;
      std::cout << formatSections(sectionInfo(args->what, registry), f);
      return 0;
    }));
  });
}

}  // namespace formsim::cli
