// emc::IO: the course API over emc::Communication.
#include "emc/io.h"

#include "emc/communication.hpp"

namespace emc {

IO::IO(Communication* comm) : comm_(comm), owns_comm_(comm == 0) {
  if (comm_ == 0) comm_ = new Communication();
}

IO::~IO() {
  if (owns_comm_) delete comm_;
}

bool IO::readLaserData(LaserData& scan) { return comm_->read_laser(scan); }
bool IO::readOdometryData(OdometryData& odom) { return comm_->read_odometry(odom); }
bool IO::readControlEffort(ControlEffort& effort) { return comm_->read_effort(effort); }
void IO::sendBaseReference(double vx, double vy, double va) { comm_->send_reference(vx, vy, va); }
void IO::sendOpendoorRequest() { comm_->send_open_door(); }
bool IO::ok() { return comm_->ok(); }
void IO::speak(const std::string& text) { comm_->speak(text); }

}  // namespace emc
