// The Embree device raises every Embree error as std::runtime_error naming the RTCError.
#include "rt/embree_device.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace urbanray::rt {
namespace {

TEST(EmbreeDevice, NamesErrors) {
  EXPECT_EQ(embree_error_name(RTC_ERROR_INVALID_ARGUMENT), "RTC_ERROR_INVALID_ARGUMENT");
  EXPECT_EQ(embree_error_name(RTC_ERROR_INVALID_OPERATION), "RTC_ERROR_INVALID_OPERATION");
  EXPECT_EQ(embree_error_name(RTC_ERROR_OUT_OF_MEMORY), "RTC_ERROR_OUT_OF_MEMORY");
}

TEST(EmbreeDevice, ErrorsThrowNamingTheError) {
  const EmbreeDevice device;
  // Integer vertices are an invalid operation for a quad geometry.
  RTCGeometry geometry = rtcNewGeometry(device.handle(), RTC_GEOMETRY_TYPE_QUAD);
  try {
    rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_UINT, 4, 10);
    ADD_FAILURE() << "an integer vertex buffer was accepted";
  } catch (const std::runtime_error& error) {
    EXPECT_EQ(std::string(error.what()).rfind("Embree error RTC_ERROR_INVALID_OPERATION: ", 0), 0u)
        << error.what();
  }
  rtcReleaseGeometry(geometry);
}

TEST(EmbreeDevice, BadConfigurationThrows) {
  // Embree cannot parse the thread count, so rtcNewDevice returns no device.
  try {
    const EmbreeDevice device("threads=abc");
    ADD_FAILURE() << "a device with an unparsable configuration was created";
  } catch (const std::runtime_error& error) {
    EXPECT_STREQ(error.what(), "cannot create the Embree device: RTC_ERROR_UNKNOWN");
  }
}

}  // namespace
}  // namespace urbanray::rt
