#include "sim/trace.h"

#include <array>
#include <charconv>

namespace rfpt {

std::string_view TraceHeader() {
  return "t_s,qN1_m,qN2_m,qdN1_mps,qdN2_mps,q1_m,q2_m,qd1_mps,qd2_mps,e1_m,e2_"
         "m,"
         "rd1_mps2,rd2_mps2,r1_mps2,r2_mps2,qdd1_mps2,qdd2_mps2,F1_N,F2_N,Fd1_"
         "N,Fd2_N,"
         "theta_m1,theta_mu1,theta_muc1,theta_k1,theta_beta1,theta_lambda1,"
         "theta_m2,theta_mu2,theta_muc2,theta_k2,theta_beta2,theta_lambda2";
}

TraceWriter::TraceWriter(const std::filesystem::path& path) : file_(path) {
  file_.Write(TraceHeader());
  file_.Write("\n");
}

void TraceWriter::Write(const TraceRow& row) {
  // 33 numbers in shortest round-trip form; a fixed buffer, no allocation.
  std::array<char, 33 * 32> buf;
  char* p = buf.data();
  char* const end = buf.data() + buf.size();
  auto put = [&](double v) {
    if (p != buf.data()) *p++ = ',';
    p = std::to_chars(p, end, v).ptr;
  };
  auto put2 = [&](const Vec2& v) {
    put(v(0));
    put(v(1));
  };
  put(row.t);
  put2(row.nominal->q);
  put2(row.nominal->qd);
  put2(row.q);
  put2(row.qd);
  put2(row.record->e);
  put2(row.record->r_desired);
  put2(row.record->r);
  put2(row.qdd_realised);
  put2(row.record->force);
  put2(row.disturbance);
  for (int i = 0; i < kParams; ++i) put((*row.theta_hat)(i));
  *p++ = '\n';
  file_.Write(
      std::string_view(buf.data(), static_cast<size_t>(p - buf.data())));
}

}  // namespace rfpt
