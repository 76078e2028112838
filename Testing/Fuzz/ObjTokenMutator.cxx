#include "ObjTokenMutator.h"

#include <cctype>
#include <random>
#include <vector>

namespace ht::fuzz
{
namespace
{
const char* const kReplacements[] = { "nan", "-nan", "NaN", "inf", "-inf", "infinity", "1e999",
  "-1e999", "1e-999", "1e39", "abc", "1.5x", "0x10", "", "0", "-0", "0/0", "2147483648", "-2147483649",
  "99999999", "-99999", "1", "-1", "+1", "1e308" };

bool startsNumber(const std::string& text, size_t i)
{
  const char c = text[i];
  if (std::isdigit((unsigned char)c))
    return true;
  return (c == '-' || c == '+' || c == '.') && i + 1 < text.size() && std::isdigit((unsigned char)text[i + 1]);
}
}

bool mutateObjToken(std::string& text, unsigned seed)
{
  // Tokens that start a number, at the start of the text or after white space.
  std::vector<std::pair<size_t, size_t>> numbers;
  for (size_t i = 0; i < text.size(); ++i)
  {
    if ((i > 0 && !std::isspace((unsigned char)text[i - 1])) || !startsNumber(text, i))
      continue;
    size_t end = i;
    while (end < text.size() && !std::isspace((unsigned char)text[end]))
      ++end;
    numbers.emplace_back(i, end - i);
    i = end;
  }
  if (numbers.empty())
    return false;
  std::minstd_rand random(seed);
  const auto [start, length] = numbers[random() % numbers.size()];
  const size_t choices = sizeof kReplacements / sizeof kReplacements[0];
  text.replace(start, length, kReplacements[random() % choices]);
  return true;
}
}
