/* needlegen_linalg.c: dense linear algebra for the exponential step's setup (needlegen_linalg.h). */
#include "needlegen_linalg.h"

#include <math.h>
#include <string.h>

void ng_la_matmul(int r, int k, int c, const double* A, const double* B, double* C) {
  int i, j, l;
  for (i = 0; i < r; ++i) {
    double* ci = C + (long)i * c;
    for (j = 0; j < c; ++j) ci[j] = 0.0;
    for (l = 0; l < k; ++l) {
      const double a = A[(long)i * k + l];
      const double* bl = B + (long)l * c;
      if (a != 0.0)
        for (j = 0; j < c; ++j) ci[j] += a * bl[j];
    }
  }
}

int ng_la_solve(int n, int m, double* A, double* B, int* piv) {
  int i, j, k, p;
  for (k = 0; k < n; ++k) { /* LU with partial pivoting, rows of B swapped alongside */
    double big = 0.0, t;
    p = k;
    for (i = k; i < n; ++i)
      if (fabs(A[(long)i * n + k]) > big) big = fabs(A[(long)i * n + k]), p = i;
    if (!(big > 0.0) || !isfinite(big)) return 1;
    piv[k] = p;
    if (p != k) {
      for (j = 0; j < n; ++j) t = A[(long)k * n + j], A[(long)k * n + j] = A[(long)p * n + j], A[(long)p * n + j] = t;
      for (j = 0; j < m; ++j) t = B[(long)k * m + j], B[(long)k * m + j] = B[(long)p * m + j], B[(long)p * m + j] = t;
    }
    for (i = k + 1; i < n; ++i) {
      const double f = A[(long)i * n + k] / A[(long)k * n + k];
      A[(long)i * n + k] = f;
      if (f != 0.0) {
        for (j = k + 1; j < n; ++j) A[(long)i * n + j] -= f * A[(long)k * n + j];
        for (j = 0; j < m; ++j) B[(long)i * m + j] -= f * B[(long)k * m + j];
      }
    }
  }
  for (k = n - 1; k >= 0; --k) /* back substitution */
    for (j = 0; j < m; ++j) {
      double s = B[(long)k * m + j];
      for (i = k + 1; i < n; ++i) s -= A[(long)k * n + i] * B[(long)i * m + j];
      B[(long)k * m + j] = s / A[(long)k * n + k];
    }
  for (i = 0; i < n * m; ++i)
    if (!isfinite(B[i])) return 1;
  return 0;
}

static double norm1(int n, const double* A) { /* the 1-norm: the largest column sum */
  double norm = 0.0;
  int i, j;
  for (j = 0; j < n; ++j) {
    double col = 0.0;
    for (i = 0; i < n; ++i) col += fabs(A[(long)i * n + j]);
    if (!(col <= norm)) norm = col; /* NaN propagates */
  }
  return norm;
}

int ng_la_expm(int n, double* E, double* work, int* piv) {
  /* r_13(X) = D^{-1} N, N = V + U, D = V - U, U (odd) and V (even) parts of sum_j c_j X^j,
   * c_j = (26 - j)! 13! / (26! j! (13 - j)!), X = E / 2^s, then squared s times. The scaling s
   * follows Al-Mohy and Higham ("A new scaling and squaring algorithm for the matrix exponential",
   * SIAM J. Matrix Anal. Appl. 31(3):970-989, 2009, Algorithm 5.1, degree 13): from
   * eta = min(max(d6, d8), max(d8, d10)), d_k = ||E^k||_1^(1/k) (exact here: the matrices are
   * small), not from ||E||_1, which for the stiff, badly scaled matrices of a beam squares far
   * too often; then raised by ell, their bound on the truncation error's growth through |E|. */
  const double theta = 4.25, u = 1.1102230246251565e-16; /* theta_13 of Al-Mohy and Higham's algorithm; 2^-53 */
  const long nn = (long)n * n;
  double c[14], *X2 = work, *P = work + nn, *U = work + 2 * nn, *V = work + 3 * nn, *T = work + 4 * nn;
  double *D = work + 5 * nn, scale, n1, eta, d8;
  int i, j, k, s = 0;
  n1 = norm1(n, E);
  if (!isfinite(n1)) return 1;
  if (n1 > 0.0) { /* d6, d8, d10 from E^2, E^4 = (E^2)^2, E^6, E^8, E^10 (in U, V, T, D, P) */
    ng_la_matmul(n, n, n, E, E, X2);
    ng_la_matmul(n, n, n, X2, X2, U);  /* E^4 */
    ng_la_matmul(n, n, n, U, X2, V);   /* E^6 */
    ng_la_matmul(n, n, n, U, U, T);    /* E^8 */
    ng_la_matmul(n, n, n, V, U, D);    /* E^10 */
    d8 = pow(norm1(n, T), 1.0 / 8.0);
    eta = fmin(fmax(pow(norm1(n, V), 1.0 / 6.0), d8), fmax(d8, pow(norm1(n, D), 1.0 / 10.0)));
    if (!isfinite(eta)) return 1;
    if (eta > theta) s = (int)ceil(log2(eta / theta));
    if (s > 1000) return 1;
    { /* ell: alpha = |c_27| || |X|^27 ||_1 / ||X||_1 against u, c_27 = 13!^2 / (26! 27!) */
      double cerr = 1.0, *x = P, *y = P + n, a, nx = 0.0; /* P is free until the Pade sums (nn >= 2 n) */
      int q;
      if (n >= 2) {
        for (q = 1; q <= 13; ++q) cerr *= (double)q / (double)(13 + q);  /* 13! / (26! / 13!) */
        for (q = 1; q <= 27; ++q) cerr /= (double)q;                    /* / 27! */
        for (i = 0; i < n; ++i) x[i] = 1.0;
        for (q = 0; q < 27; ++q) { /* x <- |X|^T x: after 27, the column sums of |X|^27 */
          for (j = 0; j < n; ++j) {
            double sum = 0.0;
            for (i = 0; i < n; ++i) sum += fabs(E[(long)i * n + j]) * ldexp(1.0, -s) * x[i];
            y[j] = sum;
          }
          memcpy(x, y, n * sizeof(double));
        }
        for (j = 0; j < n; ++j) nx = fmax(nx, x[j]);
        a = cerr * nx / (n1 * ldexp(1.0, -s));
        if (!isfinite(a)) return 1; /* |X|^27 overflows: refused rather than under-scaled */
        if (a > 0.0) s += (int)fmax(ceil(log2(a / u) / 26.0), 0.0);
      }
    }
  }
  scale = ldexp(1.0, -s);
  for (i = 0; i < nn; ++i) E[i] *= scale;
  c[0] = 1.0;
  for (j = 1; j <= 13; ++j) c[j] = c[j - 1] * (double)(13 - j + 1) / ((double)j * (double)(26 - j + 1));
  /* V = sum_even c_j X^j, U = X sum_odd c_j X^(j-1), the powers X^(2i) built in P */
  ng_la_matmul(n, n, n, E, E, X2);
  memset(V, 0, nn * sizeof(double));
  memset(T, 0, nn * sizeof(double));
  for (i = 0; i < n; ++i) V[(long)i * n + i] = c[0], T[(long)i * n + i] = c[1];
  memcpy(P, X2, nn * sizeof(double));
  for (k = 2; k <= 12; k += 2) { /* P = X^k */
    for (i = 0; i < nn; ++i) V[i] += c[k] * P[i], T[i] += c[k + 1] * P[i];
    if (k < 12) {
      ng_la_matmul(n, n, n, P, X2, D);
      memcpy(P, D, nn * sizeof(double));
    }
  }
  ng_la_matmul(n, n, n, E, T, U);
  /* r_13 = (V - U)^-1 (V + U) = I + 2 (V - U)^-1 U: the identity added exactly, not carried through
   * the solve (for the beam's badly scaled matrices fifty times more accurate, measured against an
   * extended-precision Taylor series) */
  for (i = 0; i < nn; ++i) D[i] = V[i] - U[i], E[i] = U[i];
  if (ng_la_solve(n, n, D, E, piv)) return 1;
  for (i = 0; i < nn; ++i) E[i] *= 2.0;
  for (i = 0; i < n; ++i) E[(long)i * n + i] += 1.0;
  for (k = 0; k < s; ++k) {
    ng_la_matmul(n, n, n, E, E, D);
    memcpy(E, D, nn * sizeof(double));
  }
  for (i = 0; i < nn; ++i)
    if (!isfinite(E[i])) return 1;
  return 0;
}

long ng_la_van_loan_work(int n, int m) {
  const long N = n + 2L * m;
  return 7 * N * N + m;
}

int ng_la_van_loan(int n, int m, const double* A, const double* B, double h, double* Phi, double* G0, double* G1,
                   double* work, int* piv) {
  const int N = n + 2 * m;
  double *E = work, *sc = work + (long)N * N, *ew = sc + m;
  int i, j;
  for (j = 0; j < m; ++j) { /* each column of B to unit size (G0 and G1 are linear in B) */
    sc[j] = 0.0;
    for (i = 0; i < n; ++i)
      if (fabs(B[(long)i * m + j]) > sc[j]) sc[j] = fabs(B[(long)i * m + j]);
    if (sc[j] == 0.0) sc[j] = 1.0;
  }
  memset(E, 0, (long)N * N * sizeof(double));
  for (i = 0; i < n; ++i) {
    for (j = 0; j < n; ++j) E[(long)i * N + j] = A[(long)i * n + j] * h;
    for (j = 0; j < m; ++j) E[(long)i * N + n + j] = B[(long)i * m + j] / sc[j] * h;
  }
  for (j = 0; j < m; ++j) E[(long)(n + j) * N + n + m + j] = 1.0;
  if (ng_la_expm(N, E, ew, piv)) return 1;
  for (i = 0; i < n; ++i) {
    if (Phi)
      for (j = 0; j < n; ++j) Phi[(long)i * n + j] = E[(long)i * N + j];
    for (j = 0; j < m; ++j) {
      if (G0) G0[(long)i * m + j] = E[(long)i * N + n + j] * sc[j];
      if (G1) G1[(long)i * m + j] = E[(long)i * N + n + m + j] * sc[j];
    }
  }
  return 0;
}
