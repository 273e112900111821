#include <ink/core/hash.hpp>
#include <ink/core/result.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace {

ink::Result<int> parse_positive(int v) {
    if (v <= 0) {
        return ink::error(ink::ErrorKind::InvalidInput, "not positive: " + std::to_string(v));
    }
    return v;
}

ink::Result<void> twice_positive(int v) {
    INK_TRY(parse_positive(v));
    INK_TRY(parse_positive(v * 2));
    return {};
}

TEST(Result, HoldsValueOrError) {
    auto good = parse_positive(3);
    ASSERT_TRUE(good.ok());
    EXPECT_EQ(*good, 3);
    auto bad = parse_positive(-1);
    ASSERT_FALSE(bad.ok());
    EXPECT_EQ(bad.error().message, "not positive: -1");
    EXPECT_EQ(bad.error().exit_code(), 2);
}

TEST(Result, TryPropagatesFirstError) {
    EXPECT_TRUE(twice_positive(1).ok());
    auto r = twice_positive(0);
    ASSERT_FALSE(r.ok());
    EXPECT_EQ(r.error().kind, ink::ErrorKind::InvalidInput);
}

TEST(Result, InternalErrorsExitWithOne) {
    EXPECT_EQ(ink::error(ink::ErrorKind::Internal, "x").exit_code(), 1);
    EXPECT_EQ(ink::error(ink::ErrorKind::NotFound, "x").exit_code(), 2);
}

TEST(ResultDeath, WrongAlternativeAborts) {
    EXPECT_DEATH((void)parse_positive(-1).value(), "");
}

struct Key {
    std::uint32_t a;
    std::uint32_t b;
};

TEST(Hash, PodHashDependsOnEveryByte) {
    EXPECT_EQ(ink::hash_pod(Key{1, 2}), ink::hash_pod(Key{1, 2}));
    EXPECT_NE(ink::hash_pod(Key{1, 2}), ink::hash_pod(Key{2, 1}));
    EXPECT_NE(ink::hash_pod(Key{1, 2}), ink::hash_pod(Key{1, 3}));
}

} // namespace
