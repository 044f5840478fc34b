// Keyed core messages (core/text/message.h): the English text the CLI prints, placeholders by
// number (a translation may reorder them), signs and decimals in the C locale.
#include <gtest/gtest.h>

#include "calibration/acceptance_gate.h"
#include "text/message.h"

using lodestone::Message;

TEST(Message, SubstitutesByNumberInTheCLocale) {
  const Message m = Message("field %1 uT is %2 % from the expected %3 uT").arg(51.234, 2).arg(5.2, 1, true).arg(48.7, 2);
  EXPECT_EQ(m.text(), "field 51.23 uT is +5.2 % from the expected 48.70 uT");
  EXPECT_EQ(lodestone::substitute("%2 before %1", {"a", "b"}), "b before a");
  // A marker without an argument, and a literal percent sign, stay as they are.
  EXPECT_EQ(lodestone::substitute("%1 % and %3", {"x"}), "x % and %3");
  EXPECT_EQ(Message("rotation about %1'").arg('z').text(), "rotation about z'");
  EXPECT_EQ(Message("%1 samples").arg(std::size_t{200}).text(), "200 samples");
}

TEST(Message, GateShortfallsKeepTheirEnglishText) {
  lodestone::AcceptanceGate gate;
  lodestone::QualityMetrics q;
  q.gaps_pct = 48.2;
  const auto messages = gate.shortfall_messages(q);
  const auto texts = gate.shortfalls(q);
  ASSERT_FALSE(messages.empty());
  ASSERT_EQ(messages.size(), texts.size());
  EXPECT_EQ(std::string(messages.front().key), "gaps %1 % >= %2 %");
  EXPECT_EQ(texts.front().rfind("gaps 48.20 % >= ", 0), 0u) << texts.front();
  for (std::size_t i = 0; i < texts.size(); ++i) EXPECT_EQ(messages[i].text(), texts[i]);
}
