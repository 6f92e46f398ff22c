// The content filter of the assignments topic: an actor's reader passes only
// the assignments addressed to its actor id and the learner's keepalives
// (AddressedTo in messages.h), evaluated on the serialised sample. Fast DDS
// evaluates a reader's filter in the writer's participant as well when that
// participant has the same filter class registered (every participant here
// does): the learner then sends each assignment to its actor's process only,
// and the others receive nothing for it — the assignments' traffic grows with
// the workers, not with workers × processes.
//
// Thread safety: the factory and its filters are immutable once made; Fast
// DDS may evaluate from any thread.

#ifndef REMPS_COMMON_TRANSPORT_DDS_ADDRESSEE_FILTER_H_
#define REMPS_COMMON_TRANSPORT_DDS_ADDRESSEE_FILTER_H_

#include <cstddef>
#include <cstdint>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>
#include <optional>
#include <string>

namespace remps {

// The filter class name, registered on every participant.
inline constexpr char kAddresseeFilterClass[] = "REMPS_ADDRESSEE";
// The expression of an actor's filter; its one parameter is the actor id.
inline constexpr char kAddresseeFilterExpression[] = "actor_id = %0";

// The actor id of a serialised WorkAssignment (encapsulation included);
// nullopt when the bytes are not one.
std::optional<uint32_t> AddresseeOfSerializedAssignment(const uint8_t* data,
                                                        size_t length);

class AddresseeFilterFactory final
    : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  // The one instance, for every participant of the process.
  static AddresseeFilterFactory& Instance();

  // Fails (RETCODE_BAD_PARAMETER) for another class or expression, or a
  // parameter that is not one actor id.
  ReturnCode_t create_content_filter(
      const char* filter_class_name, const char* type_name,
      const eprosima::fastdds::dds::TopicDataType* data_type,
      const char* filter_expression, const ParameterSeq& filter_parameters,
      eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(
      const char* filter_class_name,
      eprosima::fastdds::dds::IContentFilter* filter_instance) override;
};

}  // namespace remps

#endif  // REMPS_COMMON_TRANSPORT_DDS_ADDRESSEE_FILTER_H_
