gaigen-profile 2
algebra gabm_c3ga_ik
generator 1.0.0
spec-hash fnv1a64:7896e318a670ee29
fallback 2 double @13 scale @10
fallback 2 double @25 scale @22
fallback 1 double @1 add synthetic_00160000 kvector0
fallback 1 double @2 gp synthetic_00160000 @1
fallback 1 double @3 add synthetic_00160000 @2
fallback 1 double @4 gp synthetic_00160000 @3
fallback 1 double @5 add synthetic_00160000 @4
fallback 1 double @6 add @5 kvector0
fallback 1 double @7 gp synthetic_00960069 @6
fallback 1 double @8 gp @7 synthetic_00000069
fallback 1 double @9 apply_unit_versor @8 synthetic_00160068
fallback 1 double @10 scale @9
fallback 1 double @11 gp @10 @10
fallback 1 double @12 scale @11
fallback 1 double @14 add @13 @12
fallback 1 double @15 gp @10 @14
fallback 1 double @16 add @13 @15
fallback 1 double @17 gp @10 @16
fallback 1 double @18 add @10 @17
fallback 1 double @19 add @18 kvector0
fallback 1 double @20 gp @19 @8
fallback 1 double @21 apply_unit_versor @20 synthetic_00160068
fallback 1 double @22 scale @21
fallback 1 double @23 gp @22 @22
fallback 1 double @24 scale @23
fallback 1 double @26 add @25 @24
fallback 1 double @27 gp @22 @26
fallback 1 double @28 add @25 @27
fallback 1 double @29 gp @22 @28
fallback 1 double @30 add @22 @29
fallback 1 double @31 add @30 kvector0
fallback 1 double @32 gp @31 @8
fallback 1 double @33 apply_unit_versor @32 point
called 6 double scale synthetic_00160068
called 6 double add synthetic_00160068 synthetic_00960069
called 4 double op point point
called 4 double op grades_2 niType
called 4 double dual synthetic_16680000
called 4 double gp synthetic_00160068 synthetic_00960069
called 3 double scale synthetic_00160000
called 3 double scale synthetic_00000068
called 3 double add synthetic_00000068 synthetic_00000069
called 2 double gp synthetic_00000068 synthetic_00000069
called 2 double gp synthetic_00160068 synthetic_00160068
called 2 double scale synthetic_00960069
called 2 double add synthetic_00960069 kvector0
called 1 double op noType point
called 1 double op direction niType
called 1 double op synthetic_01001600 niType
called 1 double dual synthetic_16000000
called 1 double gp synthetic_00160000 synthetic_00160000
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
generic 3 double e1^ni e2^ni e3^ni
generic 2 double none
generic 2 double scalar e3^ni
generic 2 double scalar e1^ni e2^ni e1^e2^e3^ni
generic 1 double e1 e2 e3 no ni
generic 1 double scalar e1^ni e2^ni e3^ni
generic 1 double scalar e1^e2 e1^e3 e2^e3 e1^ni e2^ni e3^ni
same 3 double kvector0 scalar 0x1p+0
same 1 double direction e1 -0x1.5fdd4bc0c18aep+7
same 1 double direction e2 0x1.1a6f00f885b8bp+4
same 1 double direction e3 -0x1.1bda0ff60714p+4
zero 2 double synthetic_01001600 e1_no
zero 2 double synthetic_01001600 e2_no
same 2 double synthetic_01001600 e3_no -0x1p+0
same 2 double synthetic_01001600 no_ni 0x1p-1
zero 8 double grades_2 e3_no
zero 2 double synthetic_16000000 e1_no_ni
zero 2 double synthetic_16000000 e2_no_ni
same 2 double synthetic_16000000 e3_no_ni -0x1p+0
zero 8 double synthetic_16680000 e3_no_ni
zero 14 double synthetic_00000068 e1_e3
zero 14 double synthetic_00000068 e2_e3
zero 18 double synthetic_00000069 e1_e3
zero 18 double synthetic_00000069 e2_e3
suggest function add synthetic_00160000 kvector0
end
