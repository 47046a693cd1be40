#include <gtest/gtest.h>

#include <string>

#include "cli/list_command.hpp"
#include "control/controller.hpp"
#include "localization/amcl.hpp"
#include "scenario/sections.hpp"

namespace formsim {
namespace {

TEST(List, EverySectionHasParameters) {
  const ControllerRegistry registry = builtinControllers();
  for (const std::string& what : listSections()) {
    const std::vector<SectionInfo> s = sectionInfo(what, registry);
    ASSERT_FALSE(s.empty()) << what;
    for (const SectionInfo& i : s) EXPECT_FALSE(i.params.empty()) << what << " " << i.name;
  }
  EXPECT_THROW(sectionInfo("nope", registry), std::invalid_argument);
}

TEST(List, MarkdownIsOneTableRowPerParameter) {
  const ControllerRegistry registry = builtinControllers();
  const std::string md =
      cli::formatSections(sectionInfo("amcl", registry), cli::ListFormat::kMarkdown);
  EXPECT_EQ(md.rfind("| key | unit | default | range | meaning |\n|---|---|---|---|---|\n", 0), 0u);
  std::size_t rows = 0;
  for (std::size_t p = 0; (p = md.find("\n| `", p)) != std::string::npos; ++p) ++rows;
  EXPECT_EQ(rows, AmclParams::schema().specs().size());
  EXPECT_NE(md.find("| `max_particles` |  | 2000 | [1, 1e+07] | maximum particle count |"),
            std::string::npos)
      << md;
}

TEST(List, JsonNamesEveryParameterWithItsDefaultAndRange) {
  const ControllerRegistry registry = builtinControllers();
  const std::string js = cli::formatSections(sectionInfo("body", registry), cli::ListFormat::kJson);
  EXPECT_NE(js.find("{\"name\":\"wheel_radius\",\"type\":\"number\",\"unit\":\"m\",\"default\":"
                    "\"0.125\",\"range\":\"[0.01, 1]\""),
            std::string::npos)
      << js;
}

}  // namespace
}  // namespace formsim
