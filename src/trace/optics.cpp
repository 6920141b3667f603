#include "pixsrp/trace/optics.h"

#include "pixsrp/constants.h"

namespace pixsrp {

Interaction interact(const Optics& optics, const Vec3& normalLit, const Vec3& dir, double power_W) {
  const double cosTheta = -dir.dot(normalLit);
  const double rhoS = optics.specular();
  const double rhoD = optics.diffuse();
  const double momentum = power_W / kSpeedOfLight_mps;  // [N]
  Interaction out;
  out.force_N = momentum * ((1.0 - rhoS) * dir - (2.0 * rhoS * cosTheta + (2.0 / 3.0) * rhoD) * normalLit);
  out.reflectedDir = dir + 2.0 * cosTheta * normalLit;
  out.reflectedPower_W = power_W * rhoS;
  return out;
}

}  // namespace pixsrp
