// Passes the loop rule under million-iterations.json (1000 x 1000 loops,
// its budget exactly), yet takes far longer than a few seconds on a software
// renderer: the grader's time limit is the second guard. Each iteration does
// a handful of transcendental functions: with one, llvmpipe on an idle
// 2-core machine drew the case in 1.5 s, inside the tests' 2 s limit
// (they passed only under load); with these, about 20 s.
float specularTerm(vec3 n, vec3 l, vec3 v, float alpha) {
  float s = 0.0;
  for (int i = 0; i < 1000; i++) {
    for (int j = 0; j < 1000; j++) {
      s = fract(s * 1.618 + sin(float(i) * n.x + float(j) * v.y + dot(n, l)));
      s = fract(s * 2.718 + cos(s * 3.0 + float(j) * n.z) + pow(abs(s) + 1.0, alpha * 0.01));
      s = fract(s * 1.414 + sin(s * 5.0 + float(i) * l.y) * exp(-s));
      s = fract(s * 1.732 + cos(s * 7.0 + float(i) * v.x) * log(s + 2.0));
      s = fract(s * 2.236 + sin(s * 11.0 + float(j) * l.z) * sqrt(s + 1.0));
    }
  }
  return s;
}
