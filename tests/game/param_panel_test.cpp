// F1's panel on a world without a GPU: the rows follow the style, Left / Right step each value
// within the range a level file may give, edits write the style's parameter components, and
// the HUD text highlights the selected row.
#include "param_panel.hpp"

#include <ink/styles/cel_params.hpp>
#include <ink/styles/hatch_params.hpp>

#include <gtest/gtest.h>

#include <algorithm>

namespace {

using namespace ink;
using namespace ink::game;

class Panel : public ::testing::Test {
  protected:
    void SetUp() override {
        m_object = m_world.create();
        m_panel.open(m_object, "crate");
    }
    std::vector<std::string> labels(std::string_view style) const {
        std::vector<std::string> out;
        for (const PanelRow& r : m_panel.rows(m_world, style)) {
            out.push_back(r.label);
        }
        return out;
    }
    std::string value(std::string_view style, const std::string& label) const {
        for (const PanelRow& r : m_panel.rows(m_world, style)) {
            if (r.label == label) {
                return r.value;
            }
        }
        return "(no row " + label + ")";
    }
    // Selects the row called `label` from the top.
    void choose(std::string_view style, const std::string& label) {
        const std::vector<std::string> all = labels(style);
        const auto it = std::find(all.begin(), all.end(), label);
        ASSERT_NE(it, all.end()) << label;
        m_panel.select(m_world, style, -100);
        m_panel.select(m_world, style, static_cast<int>(it - all.begin()));
    }
    ecs::World m_world;
    ecs::Entity m_object;
    ParamPanel m_panel;
};

TEST_F(Panel, RowsFollowTheStyle) {
    using V = std::vector<std::string>;
    EXPECT_EQ(labels("plain"), V({"outline"}));
    EXPECT_EQ(labels("cel-rgb"), V({"shades", "dark floor", "outline"}));
    EXPECT_EQ(labels("cel-hsl"), labels("cel-rgb"));
    EXPECT_EQ(labels("cel-bands"), V({"bands", "threshold 1", "threshold 2", "band 1 shade",
                                      "band 2 shade", "band 3 shade", "outline"}));
    EXPECT_EQ(labels("hatch"), V({"hatch scale", "coords", "blend", "outline"}));
    EXPECT_EQ(labels("combined"), V({"cel model", "order", "shades", "dark floor", "hatch scale",
                                     "coords", "blend", "outline"}));
    EXPECT_EQ(labels("a-style-of-the-game"), V({"outline"})) << "unknown styles: outline only";
    // The defaults are the style's own (an object without parameter components).
    EXPECT_EQ(value("cel-rgb", "shades"), std::to_string(styles::DEFAULT_SHADES));
    EXPECT_EQ(value("cel-bands", "threshold 2"), "0.60");
    EXPECT_EQ(value("hatch", "coords"), "uv");
    EXPECT_EQ(value("plain", "outline"), "off");
}

TEST_F(Panel, StepsStayInTheFilesRangesAndWriteTheComponent) {
    choose("cel-rgb", "shades");
    EXPECT_FALSE(m_world.has<styles::CelParams>(m_object));
    const std::optional<PanelRow> up = m_panel.adjust(m_world, "cel-rgb", 1);
    ASSERT_TRUE(up);
    EXPECT_EQ(up->label, "shades");
    EXPECT_EQ(up->value, "5");
    ASSERT_TRUE(m_world.has<styles::CelParams>(m_object)) << "an edit adds the component";
    EXPECT_EQ(m_world.get<styles::CelParams>(m_object).shades, 5);
    for (int i = 0; i < 40; ++i) {
        m_panel.adjust(m_world, "cel-rgb", 1);
    }
    EXPECT_EQ(m_world.get<styles::CelParams>(m_object).shades, styles::MAX_SHADES);
    EXPECT_FALSE(m_panel.adjust(m_world, "cel-rgb", 1)) << "at the end of its range: no change";
    for (int i = 0; i < 40; ++i) {
        m_panel.adjust(m_world, "cel-rgb", -1);
    }
    EXPECT_EQ(m_world.get<styles::CelParams>(m_object).shades, 1);

    choose("cel-rgb", "dark floor");
    for (int i = 0; i < 3; ++i) {
        m_panel.adjust(m_world, "cel-rgb", 1);
    }
    EXPECT_EQ(value("cel-rgb", "dark floor"), "0.18") << "0.12 + 3 x 0.02, on the grid";
    for (int i = 0; i < 100; ++i) {
        m_panel.adjust(m_world, "cel-rgb", -1);
    }
    EXPECT_FLOAT_EQ(m_world.get<styles::CelParams>(m_object).dark_floor, 0.0f);
}

TEST_F(Panel, BandsRespreadAndThresholdsStayIncreasingInsideZeroOne) {
    choose("cel-bands", "bands");
    ASSERT_TRUE(m_panel.adjust(m_world, "cel-bands", 1));
    const styles::CelParams& p = m_world.get<styles::CelParams>(m_object);
    EXPECT_EQ(p.bands, 4);
    EXPECT_FLOAT_EQ(p.thresholds[0], 0.25f);
    EXPECT_FLOAT_EQ(p.thresholds[1], 0.5f);
    EXPECT_FLOAT_EQ(p.thresholds[2], 0.75f);
    EXPECT_EQ(labels("cel-bands").size(), 1u + 3u + 4u + 1u) << "a row per threshold and band";
    EXPECT_EQ(value("cel-bands", "band 1 shade"), "#4D4D4D");
    EXPECT_EQ(value("cel-bands", "band 4 shade"), "#FFFFFF");

    choose("cel-bands", "threshold 2");
    for (int i = 0; i < 20; ++i) {
        m_panel.adjust(m_world, "cel-bands", 1);
    }
    EXPECT_LT(p.thresholds[1], p.thresholds[2]) << "never reaches the next threshold";
    for (int i = 0; i < 40; ++i) {
        m_panel.adjust(m_world, "cel-bands", -1);
    }
    EXPECT_GT(p.thresholds[1], p.thresholds[0]) << "never falls to the previous one";
    choose("cel-bands", "threshold 1");
    for (int i = 0; i < 40; ++i) {
        m_panel.adjust(m_world, "cel-bands", -1);
    }
    EXPECT_GT(p.thresholds[0], 0.0f);

    choose("cel-bands", "band 1 shade");
    m_panel.adjust(m_world, "cel-bands", 2);
    EXPECT_EQ(value("cel-bands", "band 1 shade"), "#666666") << "0.3 + 0.1 in every channel";
}

TEST_F(Panel, HatchCombinedAndOutlineValues) {
    choose("hatch", "hatch scale");
    m_panel.adjust(m_world, "hatch", 1);
    EXPECT_FLOAT_EQ(m_world.get<styles::HatchParams>(m_object).hatch_scale, 5.0f) << "x 1.25";
    choose("hatch", "coords");
    m_panel.adjust(m_world, "hatch", -1);
    EXPECT_EQ(value("hatch", "coords"), "screen") << "cycles";
    choose("hatch", "blend");
    m_panel.adjust(m_world, "hatch", 1);
    EXPECT_EQ(m_world.get<styles::HatchParams>(m_object).blend, styles::HatchBlend::Table1);

    choose("combined", "cel model");
    m_panel.adjust(m_world, "combined", 1);
    EXPECT_EQ(value("combined", "cel model"), "bands");
    EXPECT_EQ(labels("combined")[2], "bands") << "the cel rows follow the model";
    EXPECT_EQ(value("combined", "coords"), "screen") << "one HatchParams for hatch and combined";

    choose("plain", "outline");
    m_panel.adjust(m_world, "plain", 1);
    ASSERT_TRUE(m_world.has<scene::Outline>(m_object));
    EXPECT_EQ(value("plain", "outline"), "hull");
    EXPECT_EQ(value("plain", "outline width"), "2 px") << "the width row shows once on";
    choose("plain", "outline width");
    for (int i = 0; i < 40; ++i) {
        m_panel.adjust(m_world, "plain", 1);
    }
    EXPECT_EQ(value("plain", "outline width"), "8 px");
    choose("plain", "outline");
    m_panel.adjust(m_world, "plain", 2);
    EXPECT_EQ(value("plain", "outline"), "both");
    m_panel.adjust(m_world, "plain", 1);
    EXPECT_EQ(value("plain", "outline"), "off");
    EXPECT_FALSE(m_world.get<scene::Outline>(m_object).enabled);
    EXPECT_FLOAT_EQ(m_world.get<scene::Outline>(m_object).width, 8.0f) << "kept while off";
    EXPECT_EQ(labels("plain").size(), 1u);
}

TEST_F(Panel, TextHighlightsTheSelectedRow) {
    choose("cel-rgb", "dark floor");
    const std::vector<render::HudLine> lines = m_panel.lines(m_world, "cel-rgb");
    ASSERT_GE(lines.size(), 4u);
    EXPECT_EQ(lines[0].text, "crate (cel-rgb)");
    EXPECT_EQ(lines[0].kind, render::HudLineKind::Heading);
    EXPECT_EQ(lines[1].kind, render::HudLineKind::Normal);
    EXPECT_EQ(lines[2].kind, render::HudLineKind::Selected);
    EXPECT_EQ(lines[2].text.substr(0, 2), "> ");
    EXPECT_NE(lines[2].text.find("0.12"), std::string::npos) << lines[2].text;

    m_panel.select(m_world, "cel-rgb", 100);
    EXPECT_EQ(m_panel.selected(m_world, "cel-rgb"), 2) << "clamped to the last row";
}

TEST(PanelTarget, NothingUnderTheCrosshairOrAGoneObjectEditsNothing) {
    ecs::World world;
    ParamPanel panel;
    panel.open(std::nullopt, "");
    EXPECT_TRUE(panel.is_open());
    EXPECT_TRUE(panel.rows(world, "cel-rgb").empty());
    EXPECT_FALSE(panel.adjust(world, "cel-rgb", 1));
    EXPECT_EQ(panel.lines(world, "cel-rgb")[1].text, "nothing under the crosshair");

    const ecs::Entity e = world.create();
    panel.open(e, "crate");
    world.destroy(e);
    EXPECT_TRUE(panel.rows(world, "cel-rgb").empty());
    EXPECT_FALSE(panel.adjust(world, "cel-rgb", 1));
    panel.close();
    EXPECT_FALSE(panel.is_open());
}

} // namespace
