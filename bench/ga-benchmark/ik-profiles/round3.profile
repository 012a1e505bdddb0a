gaigen-profile 2
algebra gabm_c3ga_ik
generator 1.0.0
spec-hash fnv1a64:7896e318a670ee29
fallback 2 double @8 scale @5
fallback 2 double @20 scale @17
fallback 1 double @1 add synthetic_00160001 kvector0
fallback 1 double @2 gp synthetic_00960069 @1
fallback 1 double @3 gp @2 synthetic_00000069
fallback 1 double @4 apply_unit_versor @3 synthetic_00160068
fallback 1 double @5 scale @4
fallback 1 double @6 gp @5 @5
fallback 1 double @7 scale @6
fallback 1 double @9 add @8 @7
fallback 1 double @10 gp @5 @9
fallback 1 double @11 add @8 @10
fallback 1 double @12 gp @5 @11
fallback 1 double @13 add @5 @12
fallback 1 double @14 add @13 kvector0
fallback 1 double @15 gp @14 @3
fallback 1 double @16 apply_unit_versor @15 synthetic_00160068
fallback 1 double @17 scale @16
fallback 1 double @18 gp @17 @17
fallback 1 double @19 scale @18
fallback 1 double @21 add @20 @19
fallback 1 double @22 gp @17 @21
fallback 1 double @23 add @20 @22
fallback 1 double @24 gp @17 @23
fallback 1 double @25 add @17 @24
fallback 1 double @26 add @25 kvector0
fallback 1 double @27 gp @26 @3
fallback 1 double @28 apply_unit_versor @27 point
called 6 double scale synthetic_00160068
called 6 double add synthetic_00160068 synthetic_00960069
called 4 double op point point
called 4 double op grades_2 niType
called 4 double dual synthetic_16680000
called 4 double gp synthetic_00160068 synthetic_00960069
called 3 double scale synthetic_00160000
called 3 double scale synthetic_00000068
called 3 double add synthetic_00000068 synthetic_00000069
called 2 double add synthetic_00160000 kvector0
called 2 double gp synthetic_00160000 synthetic_00160000
called 2 double gp synthetic_00000068 synthetic_00000069
called 2 double gp synthetic_00160068 synthetic_00160068
called 2 double scale synthetic_00960069
called 2 double add synthetic_00960069 kvector0
called 1 double op noType point
called 1 double op direction niType
called 1 double op synthetic_01001600 niType
called 1 double gp synthetic_00160000 synthetic_00160001
called 1 double dual synthetic_16000000
called 1 double add synthetic_00160000 synthetic_00160000
called 1 double normalize synthetic_00160068
called 1 double gp synthetic_00000068 synthetic_00000068
called 1 double scale synthetic_00000069
called 1 double add synthetic_00000069 kvector0
called 1 double apply_unit_versor synthetic_00000069 synthetic_00160068
called 1 double apply_unit_versor synthetic_00000069 point
called 1 double gp synthetic_00960069 synthetic_00000069
called 1 double apply_unit_versor synthetic_00960069 point
called 1 double apply_unit_versor synthetic_00960069 synthetic_00160068
generic 15 double scalar e1^e2 e1^e3 e2^e3 e1^ni e2^ni e3^ni e1^e2^e3^ni
generic 8 double e1^e2 e1^e3 e2^e3 e1^ni e2^ni e3^ni
generic 2 double scalar e3^ni
generic 2 double scalar e1^ni e2^ni e1^e2^e3^ni
generic 1 double e1 e2 e3 no ni
generic 1 double scalar e1^ni e2^ni e3^ni
generic 1 double scalar e1^e2 e1^e3 e2^e3 e1^ni e2^ni e3^ni
same 1 double direction e1 -0x1.5fdd4bc0c18acp+7
same 1 double direction e2 0x1.1a6f00f885b8bp+4
same 1 double direction e3 -0x1.1bda0ff60714p+4
zero 18 double synthetic_00000069 e1_e3
zero 18 double synthetic_00000069 e2_e3
zero 8 double grades_2 e3_no
zero 8 double synthetic_16680000 e3_no_ni
zero 14 double synthetic_00000068 e1_e3
zero 14 double synthetic_00000068 e2_e3
same 2 double synthetic_01001600 no_ni 0x1p-1
same 2 double synthetic_01001600 e3_no -0x1p+0
zero 2 double synthetic_01001600 e1_no
zero 2 double synthetic_01001600 e2_no
same 2 double synthetic_16000000 e3_no_ni -0x1p+0
zero 2 double synthetic_16000000 e1_no_ni
zero 2 double synthetic_16000000 e2_no_ni
zero 3 double synthetic_00160001 scalar
suggest function add synthetic_00160001 kvector0
end
