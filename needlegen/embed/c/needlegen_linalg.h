/* needlegen_linalg.h: the dense linear algebra of the exponential step's setup (needlegen_linalg.c):
 * LU solves and the matrix exponential behind Van Loan's integrals. Matrices are
 * row-major; every function works in the caller's buffers (no allocation) and returns 0, or 1 for
 * a singular matrix or a value that is not finite. Internal to the exported runtime. */
#ifndef NEEDLEGEN_LINALG_H
#define NEEDLEGEN_LINALG_H

/* C (r x c) = A (r x k) B (k x c); C may not alias A or B. */
void ng_la_matmul(int r, int k, int c, const double* A, const double* B, double* C);

/* Solve A X = B for X (n x m, into B), A (n x n) overwritten by its LU factors (partial pivoting);
 * piv: n ints. */
int ng_la_solve(int n, int m, double* A, double* B, int* piv);

/* E <- exp(E) (n x n), by scaling and squaring with the [13/13] Pade approximant (Higham, "The
 * scaling and squaring method for the matrix exponential revisited", SIAM J. Matrix Anal. Appl.
 * 26(4):1179-1193, 2005), the scaling chosen as in Al-Mohy and Higham 2009 (needlegen_linalg.c).
 * work: 6 n^2 doubles; piv: n ints. */
int ng_la_expm(int n, double* E, double* work, int* piv);

/* Van Loan's integrals of z' = A z + B g over a step h with g linear across it (needlegen/runtime/
 * exponential.py, van_loan): Phi = e^{A h} (n x n), G0 = int_0^h e^{A s} ds B and
 * G1 = int_0^h e^{A (h - s)} (s / h) ds B (n x m each), from one exponential of the augmented
 * matrix [[A h, B h, 0], [0, 0, I], [0, 0, 0]] (N = n + 2 m), B's columns scaled to unit size first.
 * work: N^2 + 6 N^2 + m doubles; piv: N ints. Phi, G0, G1 may be NULL when not wanted. */
int ng_la_van_loan(int n, int m, const double* A, const double* B, double h, double* Phi, double* G0, double* G1,
                   double* work, int* piv);

/* doubles of work ng_la_van_loan needs for n and m */
long ng_la_van_loan_work(int n, int m);

#endif /* NEEDLEGEN_LINALG_H */
