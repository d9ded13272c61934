// Disassemble, then assemble: the same image, for every program in the
// repository and for thousands of random images.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "asm/disassembler.hpp"
#include "emulator/files/atomic_file.hpp"
#include "test_support.hpp"

namespace maniac::assembly {
namespace {

namespace fs = std::filesystem;

void expect_round_trip(const Image& image, const std::string& what) {
  const std::string text = disassemble(image);
  const Assembly back = assemble("disassembled.mas", text, testing::memory_reader({}));
  ASSERT_TRUE(back.ok()) << what << "\n" << format_diagnostics(back) << text;
  ASSERT_EQ(back.image(), image) << what << "\n" << text;
}

// A random image: some words are random orders (mostly well formed, so the
// order path is exercised), some random bits, some zero; random gaps; a
// random start; random symbols in the order the assembler writes them.
Image random_image(std::mt19937_64& rng) {
  Image image;
  std::uniform_int_distribution<int> percent(0, 99);
  const int density = percent(rng);
  for (unsigned a = 0; a < kMemoryWords; ++a) {
    if (percent(rng) >= density) continue;
    Word w = 0;
    const int kind = percent(rng);
    auto random_order = [&] {
      const auto code = static_cast<std::uint8_t>(percent(rng) < 90 ? rng() % kOpCount : rng() % 256);
      const auto address = static_cast<std::uint16_t>(percent(rng) < 80 ? rng() % kMemoryWords : rng() % 4096);
      const OrderInfo* info = order_info(code);
      if (info && info->operand == Operand::None && percent(rng) < 80) return Order{code, 0};
      if (info && info->operand == Operand::Character && percent(rng) < 80) return Order{code, static_cast<std::uint16_t>(address % 42)};
      return Order{code, address};
    };
    if (kind < 60) w = make_word(random_order(), random_order());
    else if (kind < 95) w = from_bits(rng() & kWordMask);
    image.set(a, w);
  }
  if (percent(rng) < 30) {
    image.start_word = static_cast<std::uint32_t>(rng() % kMemoryWords);
    image.start_right = percent(rng) < 50;
  }
  const int symbols = percent(rng) < 50 ? 0 : percent(rng) % 12;
  std::set<std::string> used;
  for (int i = 0; i < symbols; ++i) {
    std::string name = std::string(1, static_cast<char>('a' + rng() % 26)) + std::to_string(rng() % 1000);
    if (!used.insert(name).second) continue;
    image.symbols.push_back({name, static_cast<std::uint32_t>(rng() % (kMemoryWords + 1))});
  }
  std::sort(image.symbols.begin(), image.symbols.end(), [](const Symbol& a, const Symbol& b) {
    return a.value != b.value ? a.value < b.value : a.name < b.name;
  });
  return image;
}

TEST(RoundTrip, ThousandsOfRandomImages) {
  std::mt19937_64 rng(1953);
  for (int i = 0; i < 3000; ++i) {
    const Image image = random_image(rng);
    expect_round_trip(image, "random image " + std::to_string(i));
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(RoundTrip, EdgeImages) {
  Image empty;
  empty.set(0, 0);
  expect_round_trip(empty, "one zero word");
  Image full;
  for (unsigned a = 0; a < kMemoryWords; ++a) full.set(a, from_bits(0x5555555555 ^ a));
  full.symbols.push_back({"end", kMemoryWords});
  expect_round_trip(full, "full memory");
  Image last;
  last.set(kMemoryWords - 1, kWordMin);
  last.start_word = kMemoryWords - 1;
  last.start_right = true;
  expect_round_trip(last, "the last word only");
}

TEST(RoundTrip, EveryProgramInTheRepository) {
  int count = 0;
  for (const char* folder : {"golden", "../../asm/programs"}) {
    const fs::path dir = testing::data_path(folder);
    if (!fs::exists(dir)) continue;
    // The programs themselves; libraries (lib/, lib_*.mas) are included by them.
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().extension() != ".mas" || e.path().stem().string().find("lib_") == 0) continue;
      const Assembly a = assemble(e.path().string(), read_file(e.path().string()));
      ASSERT_TRUE(a.ok()) << format_diagnostics(a);
      expect_round_trip(a.image(), e.path().string());
      ++count;
    }
  }
  EXPECT_GE(count, 5);
}

}  // namespace
}  // namespace maniac::assembly
