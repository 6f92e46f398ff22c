#include "common/transport/dds/addressee_filter.h"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <charconv>
#include <cstring>

#include "common/transport/messages.h"

namespace remps {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

// Passes the samples addressed to one actor. A sample it cannot read is
// passed: the reader's own deserialisation refuses it, and the actor counts it.
class AddresseeFilter final : public dds::IContentFilter {
 public:
  explicit AddresseeFilter(uint32_t actor) : actor_(actor) {}
  bool evaluate(const SerializedPayload& payload,
                const FilterSampleInfo& /*sample_info*/,
                const GUID_t& /*reader_guid*/) const override {
    const std::optional<uint32_t> addressee =
        AddresseeOfSerializedAssignment(payload.data, payload.length);
    return !addressee || *addressee == actor_ ||
           *addressee == kUnassignedActorId;
  }

 private:
  uint32_t actor_;
};

std::optional<uint32_t> ActorIdParameter(const char* text) {
  if (text == nullptr) return std::nullopt;
  const char* end = text + std::strlen(text);
  uint32_t actor = 0;
  const auto [stop, error] = std::from_chars(text, end, actor);
  if (error != std::errc() || stop != end || stop == text) return std::nullopt;
  return actor;
}

}  // namespace

std::optional<uint32_t> AddresseeOfSerializedAssignment(const uint8_t* data,
                                                        size_t length) {
  if (data == nullptr) return std::nullopt;
  // Fast CDR reads, never writes, through the buffer.
  eprosima::fastcdr::FastBuffer buffer(
      reinterpret_cast<char*>(const_cast<uint8_t*>(data)), length);
  eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                             eprosima::fastcdr::Cdr::DDS_CDR);
  try {
    cdr.read_encapsulation();
    std::string run_id;  // the first field; the actor id follows
    cdr >> run_id;
    uint32_t actor = 0;
    cdr >> actor;
    return actor;
  } catch (const eprosima::fastcdr::exception::Exception&) {
    return std::nullopt;
  }
}

AddresseeFilterFactory& AddresseeFilterFactory::Instance() {
  static AddresseeFilterFactory factory;
  return factory;
}

ReturnCode_t AddresseeFilterFactory::create_content_filter(
    const char* filter_class_name, const char* /*type_name*/,
    const dds::TopicDataType* /*data_type*/, const char* filter_expression,
    const ParameterSeq& filter_parameters,
    dds::IContentFilter*& filter_instance) {
  // The expression is null when only the parameters of a filter change.
  const bool expression_ok =
      filter_expression == nullptr
          ? filter_instance != nullptr
          : std::strcmp(filter_expression, kAddresseeFilterExpression) == 0;
  if (filter_class_name == nullptr ||
      std::strcmp(filter_class_name, kAddresseeFilterClass) != 0 ||
      !expression_ok || filter_parameters.length() != 1)
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  const std::optional<uint32_t> actor = ActorIdParameter(filter_parameters[0]);
  if (!actor) return ReturnCode_t::RETCODE_BAD_PARAMETER;
  // An update passes the old instance, whose ownership comes with it. Every
  // instance is one of ours (IContentFilter has no virtual destructor).
  delete static_cast<AddresseeFilter*>(filter_instance);
  filter_instance = new AddresseeFilter(*actor);
  return ReturnCode_t::RETCODE_OK;
}

ReturnCode_t AddresseeFilterFactory::delete_content_filter(
    const char* /*filter_class_name*/, dds::IContentFilter* filter_instance) {
  delete static_cast<AddresseeFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

}  // namespace remps
