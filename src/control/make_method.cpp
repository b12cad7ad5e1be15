#include "impctl/control/make_method.hpp"

#include "impctl/control/db_ic.hpp"
#include "impctl/control/im_ic.hpp"
#include "impctl/control/pb_ic.hpp"

namespace impctl {

std::unique_ptr<ImpedanceController> make_method(Method method, const MethodParts& p) {
  switch (method) {
    case Method::kDynamicsBased:
      return std::make_unique<DynamicsBasedController>(p.belief, p.axes, p.pb_model, p.trajectory, p.jacobian_damping,
                                                       p.null_space);
    case Method::kPositionBased:
      return std::make_unique<PositionBasedController>(p.belief, p.axes, p.pb_model, p.trajectory, p.pb_loop,
                                                       p.jacobian_damping, p.ik);
    case Method::kInstantaneousModel: break;
  }
  return std::make_unique<InstantaneousModelController>(p.belief, p.axes, p.im_model, p.trajectory, p.im_loop,
                                                        p.jacobian_damping, p.ik);
}

}  // namespace impctl
