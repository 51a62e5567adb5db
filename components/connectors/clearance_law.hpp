// How a clearance spring pushes once its gap is closed. The TERM listing uses
// K*delta (the whole relative displacement, so the force jumps from 0 to K*gap
// on touching: a sidebearer jumps to ~4 MN); the continuous law K*(delta - gap)
// is the Modelica ElastoGap statement. Chosen per connector by `law`.
#pragma once

namespace railcar {

enum class ClearanceLaw : int { listing = 0, continuous = 1 };

}  // namespace railcar
