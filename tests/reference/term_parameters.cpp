#include "term_parameters.hpp"

#include <stdexcept>

#include "term_constants.hpp"

namespace term {

Parameters listing_parameters() {
  Parameters p;
  p.source = "listing";
  // PROGRAM MAIN, "THE SYSTEM PROPERTIES" assignments (not the comments above them).
  p.MC = 92915.0;
  p.MB = 619.0;
  p.MS = 447.0;
  p.MW = 1427.0;
  p.LCAR = 14.75;
  p.WCAR = 3.50;
  p.LB = 2.01;
  p.LS = 1.78;
  p.LW = 1.43;
  p.LCEN = 11.89;
  p.LRATIO = p.LCEN / p.LCAR;
  p.DCEN = .356;
  p.LCB = 1.27;
  p.LCGCAR = 1.75;
  p.LCGB = .12;
  p.ICP = (p.MC * (p.LCAR * p.LCAR)) / 12.0;  // ICP = (MC * LCAR**2) / 12.D0
  p.ICR = (p.MC * (p.WCAR * p.WCAR)) / 12.0;  // ICR = (MC * WCAR**2) / 12.D0
  p.IB = 249.0;
  p.IS = 158.0;
  p.IW = 850.0;
  p.EI = 3.00e08;
  p.GJR = 2.00e08;
  p.CCB = .0065;  // the comment says .01 M, Table 4 says 0.007
  p.CSLC = .005;
  p.CSLT = .005;
  p.CSVC = .05;  // printed "CSV = .05D0" (OCR): COMMON/CLEAR/ has CSVC
  p.CSVT = .05;
  p.KCB = 6.27e08;
  p.KCENL = 3.71e08;
  p.KCENV = 3.75e07;
  p.KSUSL = 1.96e06;
  p.KSUSV = 3.93e06;
  p.KSUSCL = 1.46e07;
  p.KSUSCV = 5.62e07;
  p.KSUSFL = 1.e09;
  p.KSUSFV = 1.e09;
  p.KRAIL = 1.75e07;
  p.CRAIL = 22500.0;  // Tables 3 and 4: 17,500
  p.CSUSV1 = 3.50e06;
  p.CSUSV2 = 146000.0;
  p.C0 = 89000.0;
  p.FRICTL = 55000.0;  // the comment says 17,500; Table 4 22000; Table 3 9000
  p.FRICTV = 55000.0;
  p.CBEND = 125000.0;  // FUNCT V(10) literal
  p.CTORS = 250000.0;  // FUNCT V(12) literal
  return p;
}

namespace {
// Values common to Tables 3 and 4 (identical rows), and the FUNCT damping literals
// as the thesis text states them (eq. 3.5.3: 125 000; eq. 3.5.4 and 3.7.6: 300 000).
void fill_table_common(Parameters& p) {
  p.WCAR = 3.50;
  p.LCB = 1.27;
  p.LB = 2.01;
  p.LW = 1.43;
  p.DCEN = .356;
  p.LCGCAR = 1.75;
  p.LCGB = .12;
  p.EI = 3.00e08;
  p.GJR = 2.00e08;
  p.KCB = 6.27e08;
  p.KCENL = 3.71e08;
  p.KCENV = 3.75e07;
  p.KSUSCL = 1.46e07;
  p.KSUSCV = 5.62e07;
  p.KSUSFL = 1.0e09;
  p.KSUSFV = 1.0e09;
  p.KRAIL = 1.75e07;
  p.CRAIL = 17500.0;
  p.CSUSV1 = 3.5e06;
  p.CSUSV2 = 146000.0;
  p.C0 = 89000.0;
  p.CCB = 0.007;
  p.CSLC = 0.005;
  p.CSLT = 0.005;
  p.CSVC = 0.05;
  p.CSVT = 0.05;
  p.CBEND = 125000.0;
  p.CTORS = 300000.0;
}
}  // namespace

Parameters table4_parameters() {
  Parameters p;
  fill_table_common(p);
  p.source = "table4";
  p.MC = 92900.0;
  p.MB = 619.0;
  p.MS = 447.0;
  p.MW = 1430.0;
  p.LCAR = 14.8;
  p.LS = 1.78;
  p.LCEN = 11.9;
  p.LRATIO = p.LCEN / p.LCAR;
  p.ICP = 1.69e6;
  p.ICR = 94900.0;
  p.IB = 249.0;
  p.IS = 158.0;
  p.IW = 850.0;
  p.FRICTL = 22000.0;
  p.FRICTV = 22000.0;
  p.KSUSL = 1.96e06;
  p.KSUSV = 3.93e06;
  return p;
}

Parameters table3_parameters() {
  Parameters p;
  fill_table_common(p);
  p.source = "table3";
  p.MC = 77200.0;
  p.MB = 527.0;
  p.MS = 350.0;
  p.MW = 1120.0;
  p.LCAR = 14.9;
  p.LS = 1.73;
  p.LCEN = 12.0;
  p.LRATIO = p.LCEN / p.LCAR;
  p.ICP = 1.43e6;
  p.ICR = 78800.0;
  p.IB = 243.0;
  p.IS = 113.0;
  p.IW = 610.0;
  p.FRICTL = 9000.0;
  p.FRICTV = 9000.0;
  p.KSUSL = 1.63e06;
  p.KSUSV = 3.56e06;
  return p;
}

Parameters parameters_by_name(const std::string& name) {
  if (name == "listing") return listing_parameters();
  if (name == "table4") return table4_parameters();
  if (name == "table3") return table3_parameters();
  throw std::invalid_argument("unknown parameter set '" + name + "' (expected listing, table4 or table3)");
}

void remove_stucki_dampers(Parameters& p) {
  p.CSUSV1 = 0.0;
  p.CSUSV2 = 0.0;
  p.C0 = 0.0;
}

double total_weight(const Parameters& p) {
  return (p.MC + 2.0 * p.MB + 4.0 * p.MS + 4.0 * p.MW) * GRAV;
}

}  // namespace term
