// The test side of the mocked BlueZ: a private dbus-daemon (started before QCoreApplication, so Qt
// Bluetooth only ever sees it; never the machine's system bus), python-dbusmock's bluez5 template on
// it, and bluez_mock_peer.py, which the tests drive line by line. Every process is stopped by its
// PID when the fixture goes away, and dies with the test process if the test crashes.
#pragma once

#include <QProcess>
#include <QString>
#include <QStringList>
#include <QTemporaryDir>

#include <memory>
#include <sys/types.h>

namespace lodestone::test {

// The private bus. Construct in main() before QCoreApplication: it sets DBUS_SYSTEM_BUS_ADDRESS
// and BLUETOOTH_FORCE_DBUS_LE_VERSION=5.66 (without it Qt 6.4 uses raw HCI sockets for LE).
class PrivateBus {
 public:
  PrivateBus();
  ~PrivateBus();
  PrivateBus(const PrivateBus&) = delete;
  PrivateBus& operator=(const PrivateBus&) = delete;

  bool ok() const { return pid_ > 0; }
  const QString& whyNot() const { return why_; }  // the skip reason when !ok()
  const QString& address() const { return address_; }
  const QString& dir() const { return dir_; }

 private:
  pid_t pid_ = -1;
  QString address_;
  QString dir_;
  QString why_;
};

// dbusmock + the peer script; start() after QCoreApplication exists.
class BluezMock {
 public:
  explicit BluezMock(const PrivateBus& bus) : bus_(bus) {}
  ~BluezMock() { stop(); }

  // False with *why set (the skip reason) when /usr/bin/python3 cannot import dbusmock.
  static bool dbusmockInstalled(QString* why);
  // False with *why set when the mock does not come up.
  bool start(const QString& peerScript, QString* why);
  void stop();

  // Sends one command line and waits for its "ok ..." / "error ..." answer; returns the answer.
  QString command(const QString& line, int timeoutMs = 5000);
  // Waits until an "event <prefix>..." line has arrived (also one that came earlier and was not
  // yet taken); returns it without "event ", or an empty string after timeoutMs.
  QString takeEvent(const QString& prefix, int timeoutMs = 5000);
  // Forgets the events not yet taken (those of an earlier test).
  void discardEvents() {
    readLines();
    events_.clear();
  }
  // Every event line received so far (without "event "), taken or not.
  const QStringList& allEvents() const { return seen_; }
  QString log() const;  // the dbusmock log, for failure messages

 private:
  bool readLines();
  static void stopProcess(QProcess* p);

  const PrivateBus& bus_;
  std::unique_ptr<QProcess> mock_;
  std::unique_ptr<QProcess> peer_;
  QStringList replies_;
  QStringList events_;
  QStringList seen_;
  QByteArray partial_;
};

}  // namespace lodestone::test
