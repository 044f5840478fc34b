// A socat pseudo-terminal pair for serial tests without hardware: two symlinked ptys joined by
// socat, started with QProcess and stopped by its PID; a POSIX writer for the "device" end.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <QDir>
#include <QFileInfo>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

namespace lodestone::test {

class SocatPair {
 public:
  static bool available() { return !QStandardPaths::findExecutable(QStringLiteral("socat")).isEmpty(); }

  SocatPair() { dir_.setAutoRemove(true); }
  ~SocatPair() { stop(); }

  QString device() const { return dir_.filePath(QStringLiteral("dev")); }  // the sensor writes here
  QString host() const { return dir_.filePath(QStringLiteral("host")); }    // the SerialSource reads here

  // Starts socat and waits (at most 5 s) for both links. Safe to call again after stop().
  bool start() {
    QFile::remove(device());  // links a killed socat left behind
    QFile::remove(host());
    process_.setProgram(QStandardPaths::findExecutable(QStringLiteral("socat")));
    process_.setArguments({QStringLiteral("pty,raw,echo=0,link=%1").arg(device()),
                           QStringLiteral("pty,raw,echo=0,link=%1").arg(host())});
    process_.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    process_.start();
    if (!process_.waitForStarted(5000)) return false;
    return QTest::qWaitFor([&] { return QFileInfo::exists(device()) && QFileInfo::exists(host()); }, 5000);
  }

  // Ends socat by its PID (SIGTERM: it removes its links), as an unplugged device would vanish.
  void stop() {
    closeDevice();
    if (process_.state() == QProcess::NotRunning) return;
    if (process_.processId() > 0) ::kill(static_cast<pid_t>(process_.processId()), SIGTERM);
    if (!process_.waitForFinished(3000)) {
      process_.kill();
      process_.waitForFinished(3000);
    }
  }

  bool openDevice() {
    closeDevice();
    fd_ = ::open(device().toLocal8Bit().constData(), O_RDWR | O_NOCTTY);
    return fd_ >= 0;
  }
  void closeDevice() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  // Blocking write of every byte (call from a writer thread for large volumes).
  bool write(const QByteArray& bytes) const {
    qsizetype done = 0;
    while (done < bytes.size()) {
      const ssize_t n = ::write(fd_, bytes.constData() + done, static_cast<size_t>(bytes.size() - done));
      if (n <= 0) return false;
      done += n;
    }
    return true;
  }
  int fd() const { return fd_; }

 private:
  QTemporaryDir dir_;
  QProcess process_;
  int fd_ = -1;
};

}  // namespace lodestone::test
