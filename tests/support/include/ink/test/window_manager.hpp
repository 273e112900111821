#pragma once
// A window manager on the test display when one is installed (openbox): without one, X servers
// ignore iconify requests and minimise steps would test nothing.

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace ink::test {

/// Starts openbox for the object's lifetime (nothing when it is not installed).
class WindowManager {
  public:
    WindowManager() {
        if (std::system("command -v openbox >/dev/null 2>&1") != 0) {
            return;
        }
        m_pid = fork();
        if (m_pid == 0) {
            execlp("openbox", "openbox", "--sm-disable", static_cast<char*>(nullptr));
            _exit(127);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    ~WindowManager() {
        if (m_pid > 0) {
            kill(m_pid, SIGTERM);
            waitpid(m_pid, nullptr, 0);
        }
    }
    WindowManager(const WindowManager&) = delete;
    WindowManager& operator=(const WindowManager&) = delete;
    /// Whether openbox was started.
    [[nodiscard]] bool running() const { return m_pid > 0; }

  private:
    pid_t m_pid = -1;
};

} // namespace ink::test
