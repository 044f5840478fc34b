# lodestone_sensors: sample sources (QObjects emitting RawSamples, state and errors). Transports move
# bytes only; parsing lives in core/protocols. The simulator and the replay source need no hardware.
add_library(lodestone_sensors STATIC
  sample_source.cpp
  simulated_source.cpp
  replay_source.cpp
  source_statistics.cpp
  parsed_stream_source.cpp
  serial_source.cpp
  source_uri.cpp
  raw_log_recorder.cpp
  bluetooth_scanner.cpp
  bluetooth_classic_source.cpp
  ble_source.cpp
  bluetooth_uri.cpp
)
target_include_directories(lodestone_sensors PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lodestone_sensors
  PUBLIC lodestone_core Qt6::Core Qt6::SerialPort Qt6::Bluetooth
  PRIVATE lodestone_flags)
