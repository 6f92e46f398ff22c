#include "common/config/overrides.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/stubs/strutil.h>
#include <google/protobuf/text_format.h>

#include <memory>
#include <string>
#include <vector>

#include "common/base/closest_name.h"

namespace remps {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::TextFormat;

std::vector<std::string> Split(std::string_view text, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t end = text.find(separator, start);
    parts.emplace_back(text.substr(start, end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::string Trim(std::string s) {
  const size_t begin = s.find_first_not_of(" \t");
  const size_t end = s.find_last_not_of(" \t");
  return begin == std::string::npos ? "" : s.substr(begin, end - begin + 1);
}

class SilentErrors : public google::protobuf::io::ErrorCollector {
 public:
  void AddError(int, int column, const std::string& message) override {
    if (first.empty())
      first = "column " + std::to_string(column + 1) + ": " + message;
  }
  std::string first;
};

std::string Quoted(const std::string& value) {
  if (!value.empty() && (value.front() == '"' || value.front() == '\''))
    return value;
  return "\"" + google::protobuf::CEscape(value) + "\"";
}

// Parses `text` (fields of `message`'s type) into a scratch message; nothing
// changes on error, which names the path and the value.
Result<std::unique_ptr<Message>> ParseScratch(const Message& message,
                                              const std::string& text,
                                              const std::string& path,
                                              const std::string& value,
                                              const std::string& type) {
  std::unique_ptr<Message> scratch(message.New());
  SilentErrors errors;
  TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, scratch.get())) {
    return InvalidArgumentError(
        "override " + path + ": '" + value + "' is not a valid " + type +
        (errors.first.empty() ? "" : " (" + errors.first + ")"));
  }
  return scratch;
}

// Sets the entry `key` of the map `field` of `message` (added or replaced).
Status SetMapEntry(Message& message, const FieldDescriptor& field,
                   const std::string& key, const std::string& value,
                   const std::string& path) {
  const FieldDescriptor* value_field = field.message_type()->map_value();
  if (value_field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
    return InvalidArgumentError("override " + path +
                                ": the map's values are messages");
  }
  const std::string text_value =
      value_field->cpp_type() == FieldDescriptor::CPPTYPE_STRING ? Quoted(value)
                                                                 : value;
  REMPS_ASSIGN_OR_RETURN(
      std::unique_ptr<Message> scratch,
      ParseScratch(message,
                   field.name() + " { key: \"" +
                       google::protobuf::CEscape(key) + "\"" +
                       " value: " + text_value + " }",
                   path, value, std::string(value_field->type_name()) + " value"));
  std::vector<const FieldDescriptor*> set;
  scratch->GetReflection()->ListFields(*scratch, &set);
  if (set.size() != 1 || set[0] != &field ||
      scratch->GetReflection()->FieldSize(*scratch, &field) != 1) {
    return InvalidArgumentError("override " + path + ": '" + value +
                                "' sets more than the field " + path);
  }
  message.MergeFrom(*scratch);  // a map merges by key: the new value wins
  return OkStatus();
}

}  // namespace

Status ApplyOverride(std::string_view assignment, Message& root) {
  const size_t equals = assignment.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    return InvalidArgumentError("override '" + std::string(assignment) +
                                "' is not of the form field.path=value");
  }
  const std::string path = Trim(std::string(assignment.substr(0, equals)));
  const std::string value = Trim(std::string(assignment.substr(equals + 1)));
  const std::vector<std::string> names = Split(path, '.');
  Message* message = &root;
  for (size_t i = 0; i < names.size(); ++i) {
    const FieldDescriptor* field =
        message->GetDescriptor()->FindFieldByName(names[i]);
    if (field == nullptr) {
      const google::protobuf::Descriptor* type = message->GetDescriptor();
      std::vector<std::string> fields;
      for (int f = 0; f < type->field_count(); ++f)
        fields.push_back(type->field(f)->name());
      const auto closest = ClosestName(names[i], fields);
      return NotFoundError(
          "override " + path + ": " + type->name() + " has no field '" +
          names[i] + "'" +
          (closest ? "; did you mean '" + *closest + "'?" : std::string()));
    }
    const bool last = i + 1 == names.size();
    // A map's key is the path's last name: params.step_wait_ms=2.
    if (field->is_map() && i + 2 == names.size())
      return SetMapEntry(*message, *field, names[i + 1], value, path);
    if (!last) {
      if (field->cpp_type() != FieldDescriptor::CPPTYPE_MESSAGE ||
          field->is_repeated()) {
        return InvalidArgumentError(
            "override " + path + ": '" + names[i] +
            "' is not a message field, so it has no sub-fields");
      }
      message = message->GetReflection()->MutableMessage(message, field);
      continue;
    }
    if (field->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
      return InvalidArgumentError("override " + path + ": '" + names[i] +
                                  "' is a message; set one of its fields");
    }
    // Parse "name: value" (or "name: [v1, v2]") into an empty message of the
    // same type with a silent parser, then merge: a bad value changes nothing.
    std::string text_value = value;
    if (field->cpp_type() == FieldDescriptor::CPPTYPE_STRING &&
        !value.empty() && value.front() != '"' && value.front() != '\'') {
      text_value = "\"" + google::protobuf::CEscape(value) + "\"";
    }
    if (field->is_repeated()) text_value = "[" + text_value + "]";
    std::unique_ptr<Message> scratch(message->New());
    SilentErrors errors;
    TextFormat::Parser parser;
    parser.RecordErrorsTo(&errors);
    if (!parser.ParseFromString(field->name() + ": " + text_value,
                                scratch.get())) {
      return InvalidArgumentError(
          "override " + path + ": '" + value + "' is not a valid " +
          field->type_name() + (field->is_repeated() ? " list" : " value") +
          (errors.first.empty() ? "" : " (" + errors.first + ")"));
    }
    // Exactly the one field: "seed=1 iterations: 5" would otherwise set two.
    std::vector<const FieldDescriptor*> set;
    scratch->GetReflection()->ListFields(*scratch, &set);
    if (set.size() != 1 || set[0] != field) {
      return InvalidArgumentError("override " + path + ": '" + value +
                                  "' sets more than the field " + path);
    }
    if (field->is_repeated())
      message->GetReflection()->ClearField(message, field);
    message->MergeFrom(*scratch);
    return OkStatus();
  }
  return OkStatus();
}

}  // namespace remps
