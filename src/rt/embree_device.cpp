#include "rt/embree_device.h"

#include <stdexcept>

namespace urbanray::rt {
namespace {

// Embree reports errors through this callback from inside the failing API call; throwing
// here unwinds out of that call (Embree is C++ built with exceptions), so no error goes
// unnoticed.
void throw_on_error(void* /*user*/, RTCError error, const char* message) {
  throw std::runtime_error("Embree error " + embree_error_name(error) + ": " +
                           (message != nullptr ? message : ""));
}

}  // namespace

std::string embree_error_name(RTCError error) {
  switch (error) {
    case RTC_ERROR_NONE: return "RTC_ERROR_NONE";
    case RTC_ERROR_UNKNOWN: return "RTC_ERROR_UNKNOWN";
    case RTC_ERROR_INVALID_ARGUMENT: return "RTC_ERROR_INVALID_ARGUMENT";
    case RTC_ERROR_INVALID_OPERATION: return "RTC_ERROR_INVALID_OPERATION";
    case RTC_ERROR_OUT_OF_MEMORY: return "RTC_ERROR_OUT_OF_MEMORY";
    case RTC_ERROR_UNSUPPORTED_CPU: return "RTC_ERROR_UNSUPPORTED_CPU";
    case RTC_ERROR_CANCELLED: return "RTC_ERROR_CANCELLED";
  }
  return "RTCError " + std::to_string(static_cast<int>(error));
}

EmbreeDevice::EmbreeDevice(const char* config) {
  device_ = rtcNewDevice(config);
  if (device_ == nullptr) {
    // Errors of rtcNewDevice are kept by the null device.
    throw std::runtime_error("cannot create the Embree device: " +
                             embree_error_name(rtcGetDeviceError(nullptr)));
  }
  rtcSetDeviceErrorFunction(device_, throw_on_error, nullptr);
}

EmbreeDevice::~EmbreeDevice() { rtcReleaseDevice(device_); }

}  // namespace urbanray::rt
