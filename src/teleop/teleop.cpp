// `rosrun romeo teleop [_robot_id:=N]`: drive a romeo vehicle from the keyboard. Keys change the
// command in steps (romeo/core/display/teleop_keys.h); the command is repeated on <robot ns>/cmd at a steady
// rate. q or Ctrl+C (read as a byte), SIGINT, SIGTERM or SIGHUP end it and restore the terminal.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include <ros/ros.h>

#include "raw_terminal.h"
#include "romeo/core/display/teleop_keys.h"
#include "romeo/ros/display/teleop.h"

namespace
{
std::atomic<bool> g_stop{ false };

void stopHandler(int)
{
  g_stop = true;
}

void show(const std::string& text)
{
  std::fputs(text.c_str(), stdout);
  std::fflush(stdout);
}

// Rewrites the status line in place: carriage return, then erase to the end of the line.
void showStatus(const romeo::TeleopCommand& command)
{
  show("\r\033[K" + romeo::teleopStatus(command));
}
}  // namespace

int main(int argc, char** argv)
{
  // Our own handlers: the loop must run to its end to restore the terminal, whatever stops it.
  ros::init(argc, argv, "teleop", ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
  std::signal(SIGINT, stopHandler);
  std::signal(SIGTERM, stopHandler);
  std::signal(SIGHUP, stopHandler);

  std::unique_ptr<romeo::RawTerminal> terminal;
  std::unique_ptr<romeo::TeleopPublisher> publisher;
  romeo::TeleopConfig config;
  try
  {
    const ros::NodeHandle pnh("~");
    const ros::NodeHandle robot_nh(romeo::teleopRobotNamespace(pnh));
    config = romeo::readTeleopConfig(robot_nh, pnh);
    publisher = std::make_unique<romeo::TeleopPublisher>(robot_nh, config.rate);
    terminal = std::make_unique<romeo::RawTerminal>(STDIN_FILENO);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "teleop: cannot start: %s\n", e.what());
    return 1;
  }

  ros::AsyncSpinner spinner(1);  // the publishing timer; keys are read on this thread
  spinner.start();
  show(romeo::teleopHelp(config, publisher->topic()));
  romeo::TeleopKeyDecoder decoder;
  romeo::TeleopCommand command;
  showStatus(command);
  bool quit = false;
  while (!quit && !g_stop && ros::ok())
  {
    char buf[64];
    const long n = terminal->readSome(buf, sizeof buf, 100);
    if (n < 0)
      break;  // the terminal closed
    for (const romeo::TeleopKey key : decoder.feed(buf, static_cast<std::size_t>(n)))
    {
      if (key == romeo::TeleopKey::Quit)
      {
        quit = true;
        break;
      }
      command = romeo::applyKey(key, command, config);
      publisher->set(command);
    }
    if (n > 0)
      showStatus(command);
  }
  // A last stop: the vehicle would stop by its watchdog anyway, but sooner is kinder.
  command.speed = 0.0;
  publisher->set(command);
  publisher->publishNow();
  terminal.reset();  // restore the terminal before the last words
  show("\r\nteleop: bye\n");
  spinner.stop();
  ros::shutdown();
  return 0;
}
