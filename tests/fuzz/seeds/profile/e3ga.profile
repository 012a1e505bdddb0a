gaigen-profile 2
algebra e3ga
generator 1.0.0
spec-hash HASH
fallback 40 double @1 op vector bivector
fallback 40 double @2 dual @1
fallback 12 float @3 gp @2 rotor
fallback 7 double @4 grade @3 2
fallback 5 double @5 gp grades_0_2 synthetic_06
lossy 3 double rotor
called 5321 double gp vector vector
uncalled double op vector vector
generic 40 double e1 e2^e3
generic 2 double none
same 53 double rotor e2_e3 0x0p+0
zero 53 float vector e3
suggest function op vector bivector
end
