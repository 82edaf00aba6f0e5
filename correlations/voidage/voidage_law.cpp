#include "correlations/voidage/voidage_law.hpp"

#include "correlations/voidage/beetstra_2007.hpp"
#include "correlations/voidage/di_felice_1994.hpp"
#include "correlations/voidage/ergun_wen_yu.hpp"
#include "correlations/voidage/tenneti_2011.hpp"

namespace shapeflow::correlations {

std::vector<std::string> voidage_law_names() {
  return {std::string(DiFelice1994::law_name), std::string(Beetstra2007::law_name),
          std::string(Tenneti2011::law_name), std::string(ErgunWenYu::law_name)};
}

VoidageLawPtr make_voidage_law(const std::string& name) {
  if (name == DiFelice1994::law_name) return std::make_unique<DiFelice1994>();
  if (name == Beetstra2007::law_name) return std::make_unique<Beetstra2007>();
  if (name == Tenneti2011::law_name) return std::make_unique<Tenneti2011>();
  if (name == ErgunWenYu::law_name) return std::make_unique<ErgunWenYu>();
  return nullptr;
}

}  // namespace shapeflow::correlations
