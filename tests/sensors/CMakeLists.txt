# QtTest suites of src/sensors, run headless: the serial transport end to end over socat
# pseudo-terminals (skipped with the reason when socat is missing), source URIs, recording, replay.
function(lodestone_sensor_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE lodestone_sensors Qt6::Test lodestone_flags)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS Unit TIMEOUT 120)
endfunction()

lodestone_sensor_test(test_source_uri test_source_uri.cpp)
lodestone_sensor_test(test_serial_source test_serial_source.cpp socat_pair.h)
lodestone_sensor_test(test_recording_replay test_recording_replay.cpp)

# Bluetooth end to end against python-dbusmock's bluez5 template on a private D-Bus, driven by
# bluez_mock_peer.py; skipped with the reason when dbus-daemon or python3-dbusmock is missing.
lodestone_sensor_test(test_bluetooth test_bluetooth.cpp test_bluetooth_mock.cpp test_bluetooth_mock.h)
target_compile_definitions(test_bluetooth PRIVATE LODESTONE_BLUEZ_PEER="${CMAKE_CURRENT_SOURCE_DIR}/bluez_mock_peer.py")
set_tests_properties(test_bluetooth PROPERTIES LABELS Integration)
lodestone_sensor_test(test_bluetooth_uri test_bluetooth_uri.cpp)
