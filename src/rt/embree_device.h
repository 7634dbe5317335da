// An Embree 3 device whose errors raise: the error callback is installed before anything
// else is asked of the device (as in Embree's tutorials/minimal), and turns every RTCError
// into a std::runtime_error naming it.
#pragma once

#include <embree3/rtcore.h>

#include <string>

namespace urbanray::rt {

// "RTC_ERROR_INVALID_ARGUMENT" and so on.
std::string embree_error_name(RTCError error);

class EmbreeDevice {
 public:
  // config: Embree's device configuration string ("" for the defaults). Throws
  // std::runtime_error when the device cannot be created.
  explicit EmbreeDevice(const char* config = "");
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;

  RTCDevice handle() const { return device_; }

 private:
  RTCDevice device_ = nullptr;
};

}  // namespace urbanray::rt
