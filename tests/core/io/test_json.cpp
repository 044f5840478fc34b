// JSON writer and reader: escaping (control characters, UTF-8), numbers (NaN/inf -> null),
// nesting bookkeeping, and strict parsing with line:column errors.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "io/json_reader.h"
#include "io/json_writer.h"
#include "io_test_util.h"

namespace lodestone {
namespace {

TEST(JsonWriter, CompactObjectAndArray) {
  JsonWriter w;
  w.begin_object().key("n").value(3).key("xs").begin_array().value(1.5).null().value(true).end_array();
  w.key("s").value("hi").key("empty").begin_object().end_object().end_object();
  EXPECT_TRUE(w.complete());
  EXPECT_EQ(w.str(), R"({"n":3,"xs":[1.5,null,true],"s":"hi","empty":{}})");
}

TEST(JsonWriter, EscapesQuotesBackslashAndControlCharacters) {
  EXPECT_EQ(json_quote("a\"b\\c"), R"("a\"b\\c")");
  EXPECT_EQ(json_quote("\n\r\t\b\f"), R"("\n\r\t\b\f")");
  EXPECT_EQ(json_quote(std::string("\x01\x1f", 2)), R"("\u0001\u001f")");
  EXPECT_EQ(json_quote(std::string("a\0b", 3)), R"("a\u0000b")");
  EXPECT_EQ(json_quote("/"), R"("/")");
}

TEST(JsonWriter, PassesValidUtf8AndReplacesInvalidBytes) {
  EXPECT_EQ(json_quote("杭州大悦城 µT 😀"), "\"杭州大悦城 µT 😀\"");
  EXPECT_EQ(json_quote("a\xff" "b"), "\"a\xEF\xBF\xBD" "b\"");       // stray byte
  EXPECT_EQ(json_quote("\xC3"), "\"\xEF\xBF\xBD\"");                  // truncated sequence
  EXPECT_EQ(json_quote("\xC0\xAF"), "\"\xEF\xBF\xBD\xEF\xBF\xBD\"");  // overlong '/'
  EXPECT_EQ(json_quote("\xED\xA0\x80"), "\"\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD\"");  // surrogate
}

TEST(JsonWriter, NumbersRoundTripAndNonFiniteBecomeNull) {
  EXPECT_EQ(json_number(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(json_number(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json_number(-std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(json_number(3.0), "3");
  EXPECT_EQ(json_number(0.1), "0.1");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(*parse_json(json_number(third), "t").number(), third);
  JsonWriter w;
  w.begin_array().value(std::int64_t{-9007199254740993}).value(std::size_t{42}).value(false).end_array();
  EXPECT_EQ(w.str(), "[-9007199254740993,42,false]");
}

TEST(JsonWriter, PrettyPrintIndents) {
  JsonWriter w(2);
  w.begin_object().key("a").begin_array().value(1).value(2).end_array().key("b").begin_array().end_array().end_object();
  EXPECT_EQ(w.str(), "{\n  \"a\": [\n    1,\n    2\n  ],\n  \"b\": []\n}");
}

TEST(JsonWriter, MisuseIsALogicError) {
  {
    JsonWriter w;
    w.begin_object();
    EXPECT_THROW(w.value(1), std::logic_error);  // value without key
  }
  {
    JsonWriter w;
    EXPECT_THROW(w.end_array(), std::logic_error);
  }
  {
    JsonWriter w;
    w.value(1);
    EXPECT_THROW(w.value(2), std::logic_error);  // second root
  }
  {
    JsonWriter w;
    w.begin_array();
    EXPECT_FALSE(w.complete());
    EXPECT_THROW(w.end_object(), std::logic_error);
  }
}

TEST(JsonReader, ParsesEveryTypeAndKeepsOrder) {
  const JsonValue v = parse_json(R"( {"b": [1, -2.5e2, true, false, null], "a": {"s": "x\u00e9\ud83d\ude00\n"}} )", "t");
  const JsonValue::Object* obj = v.object();
  ASSERT_NE(obj, nullptr);
  ASSERT_EQ(obj->size(), 2u);
  EXPECT_EQ((*obj)[0].key, "b");
  const JsonValue::Array* arr = v.find("b")->array();
  ASSERT_EQ(arr->size(), 5u);
  EXPECT_EQ(*(*arr)[0].number(), 1.0);
  EXPECT_EQ(*(*arr)[1].number(), -250.0);
  EXPECT_EQ(*(*arr)[2].boolean(), true);
  EXPECT_EQ(*(*arr)[3].boolean(), false);
  EXPECT_TRUE((*arr)[4].is_null());
  EXPECT_EQ(*v.find("a")->find("s")->string(), "x\xC3\xA9\xF0\x9F\x98\x80\n");
  EXPECT_EQ(v.find("missing"), nullptr);
}

TEST(JsonReader, WriterOutputReadsBack) {
  JsonWriter w;
  w.begin_object().key("k\"ey").value("v\\al\x01").key("n").value(-0.125).end_object();
  const JsonValue v = parse_json(w.str(), "t");
  EXPECT_EQ(*v.find("k\"ey")->string(), "v\\al\x01");
  EXPECT_EQ(*v.find("n")->number(), -0.125);
}

TEST(JsonReader, RejectsInvalidDocumentsWithPosition) {
  using test::expect_io_error;
  expect_io_error([] { parse_json("{\"a\": 1,}", "f.json"); }, IoError::Kind::BadFormat, "f.json:1:9");
  expect_io_error([] { parse_json("[1,\n 2,\n 03]", "f.json"); }, IoError::Kind::BadFormat, "f.json:3:");
  expect_io_error([] { parse_json("\"abc", "f.json"); }, IoError::Kind::BadFormat, "unterminated");
  expect_io_error([] { parse_json("[1] x", "f.json"); }, IoError::Kind::BadFormat, "after the JSON value");
  expect_io_error([] { parse_json("", "f.json"); }, IoError::Kind::BadFormat);
  expect_io_error([] { parse_json("\"\\ud800\"", "f.json"); }, IoError::Kind::BadFormat, "surrogate");
  expect_io_error([] { parse_json("nul", "f.json"); }, IoError::Kind::BadFormat);
  expect_io_error([] { parse_json(std::string(300, '['), "f.json"); }, IoError::Kind::BadFormat, "deeply");
}

}  // namespace
}  // namespace lodestone
