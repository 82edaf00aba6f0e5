#pragma once
// Calls f(law) with the concrete class of a normal model, so that a contact loop written as a
// template over the law is compiled once per law and calls its force inline. A new law is added
// here and in make_normal_model (normal_model.cpp).
#include "core/error.hpp"
#include "dem/contact/normal_hertz_damped.hpp"
#include "dem/contact/normal_walton_braun.hpp"

namespace shapeflow::dem {

template <class F>
void with_normal_law(const NormalModel& model, F&& f) {
  if (const auto* law = dynamic_cast<const NormalWaltonBraun*>(&model)) return f(*law);
  if (const auto* law = dynamic_cast<const NormalHertzDamped*>(&model)) return f(*law);
  throw Error("normal model " + model.name() + " has no compiled contact loop");
}

}  // namespace shapeflow::dem
