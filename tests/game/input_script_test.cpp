// Input scripts (docs/game.md): the listed actions and keys, comments, and one clear error per
// bad line naming the file and line.
#include "input_script.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace {

using namespace ink;
using namespace ink::game;

TEST(InputScript, ParsesEveryActionAndKey) {
    const auto events = parse_input_script("# a walk\n"
                                           "0 press W\n"
                                           "0.5   release w   # keys ignore case\n"
                                           "\n"
                                           "1 press Space\n"
                                           "1 press Shift\n"
                                           "1.25 press A\n"
                                           "1.25 press S\n"
                                           "1.25 press D\n"
                                           "2 look -90 12.5\n"
                                           "3 resize 640 360\n"
                                           "3.5 minimize\n"
                                           "4 restore\n"
                                           "5 quit",
                                           "walk.txt");
    ASSERT_TRUE(events) << events.error().message;
    ASSERT_EQ(events->size(), 12u);
    const ScriptEvent& first = (*events)[0];
    EXPECT_EQ(first.action, ScriptAction::Press);
    EXPECT_EQ(first.key, ScriptKey::W);
    EXPECT_EQ(first.line, 2);
    EXPECT_EQ((*events)[1].action, ScriptAction::Release);
    EXPECT_EQ((*events)[1].key, ScriptKey::W);
    EXPECT_DOUBLE_EQ((*events)[1].time, 0.5);
    EXPECT_EQ((*events)[2].key, ScriptKey::Space);
    EXPECT_EQ((*events)[3].key, ScriptKey::Shift);
    EXPECT_EQ((*events)[4].key, ScriptKey::A);
    EXPECT_EQ((*events)[5].key, ScriptKey::S);
    EXPECT_EQ((*events)[6].key, ScriptKey::D);
    const ScriptEvent& look = (*events)[7];
    EXPECT_EQ(look.action, ScriptAction::Look);
    EXPECT_FLOAT_EQ(look.a, -90.0f);
    EXPECT_FLOAT_EQ(look.b, 12.5f);
    EXPECT_EQ((*events)[8].action, ScriptAction::Resize);
    EXPECT_FLOAT_EQ((*events)[8].a, 640.0f);
    EXPECT_FLOAT_EQ((*events)[8].b, 360.0f);
    EXPECT_EQ((*events)[9].action, ScriptAction::Minimize);
    EXPECT_EQ((*events)[10].action, ScriptAction::Restore);
    EXPECT_EQ((*events)[11].action, ScriptAction::Quit);
    EXPECT_DOUBLE_EQ((*events)[11].time, 5.0);
    EXPECT_EQ(script_key_name(ScriptKey::Space), "Space");
}

TEST(InputScript, ParsesTheViewKeys) {
    const auto events = parse_input_script("0 press 0\n0 press 1\n0 press 6\n0 press o\n"
                                           "0 press H\n0 press f1\n0 release 3\n0 press Up\n"
                                           "0 press down\n0 press Left\n0 press RIGHT\n"
                                           "0 press tab\n",
                                           "keys.txt");
    ASSERT_TRUE(events) << events.error().message;
    ASSERT_EQ(events->size(), 12u);
    const ScriptKey expected[] = {ScriptKey::Num0, ScriptKey::Num1,  ScriptKey::Num6,
                                  ScriptKey::O,    ScriptKey::H,     ScriptKey::F1,
                                  ScriptKey::Num3, ScriptKey::Up,    ScriptKey::Down,
                                  ScriptKey::Left, ScriptKey::Right, ScriptKey::Tab};
    for (std::size_t i = 0; i < events->size(); ++i) {
        EXPECT_EQ((*events)[i].key, expected[i]) << "line " << i + 1;
        EXPECT_TRUE(is_view_key((*events)[i].key));
    }
    EXPECT_FALSE(is_view_key(ScriptKey::Shift));
    EXPECT_EQ(script_key_name(ScriptKey::F1), "F1");
    EXPECT_FALSE(parse_input_script("0 press 7\n", "k.txt")) << "7 is no key of the game";
}

TEST(InputScript, AnEmptyScriptHasNoEvents) {
    const auto events = parse_input_script("# nothing\n\n   \n", "empty.txt");
    ASSERT_TRUE(events) << events.error().message;
    EXPECT_TRUE(events->empty());
}

TEST(InputScript, BadLinesAreOneLineErrorsWithFileAndLine) {
    const std::pair<const char*, const char*> cases[] = {
        {"0 press W\n1 jump\n", "s.txt:2: unknown action 'jump'"},
        {"0 press Q\n", "s.txt:1: unknown key 'Q'"},
        {"0 press\n", "s.txt:1: press needs a key"},
        {"x press W\n", "s.txt:1: 'x' is not a time"},
        {"-1 press W\n", "s.txt:1: '-1' is not a time"},
        {"nan press W\n", "s.txt:1: 'nan' is not a time"},
        {"inf quit\n", "s.txt:1: 'inf' is not a time"},
        {"2 press W\n1 release W\n", "s.txt:2: time 1 is before"},
        {"0 look 10\n", "s.txt:1: look needs DYAW DPITCH"},
        {"0 look 10 up\n", "s.txt:1: look needs two numbers"},
        {"0 look nan 0\n", "s.txt:1: look needs two numbers"},
        {"0 resize 0 100\n", "s.txt:1: resize needs two whole numbers"},
        {"0 resize 10.5 100\n", "s.txt:1: resize needs two whole numbers"},
        {"0 quit now\n", "s.txt:1: unexpected 'now' after quit"},
        {"0 press W S\n", "s.txt:1: unexpected 'S' after press"},
        {"3\n", "s.txt:1: missing action"},
    };
    for (const auto& [text, message] : cases) {
        const auto events = parse_input_script(text, "s.txt");
        ASSERT_FALSE(events) << text;
        EXPECT_EQ(events.error().exit_code(), 2) << text;
        EXPECT_EQ(events.error().message.find('\n'), std::string::npos) << "one line";
        EXPECT_EQ(events.error().message.rfind(message, 0), 0u)
            << "got: " << events.error().message;
    }
}

TEST(InputScript, AnUnreadableFileIsAnError) {
    const auto missing = load_input_script("/nonexistent/walk.txt");
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().exit_code(), 2);
    EXPECT_NE(missing.error().message.find("/nonexistent/walk.txt"), std::string::npos);
    const auto folder = load_input_script(std::filesystem::temp_directory_path());
    ASSERT_FALSE(folder);
    EXPECT_EQ(folder.error().exit_code(), 2);

    const auto path = std::filesystem::temp_directory_path() / "inkwell-game-script-test.txt";
    std::ofstream(path) << "0 press W\n0.5 quit\n";
    const auto read = load_input_script(path);
    ASSERT_TRUE(read) << read.error().message;
    EXPECT_EQ(read->size(), 2u);
    std::filesystem::remove(path);
}

} // namespace
