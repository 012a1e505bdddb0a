gaigen-profile 2
algebra gabm_c3ga_ik
generator 1.0.0
spec-hash fnv1a64:7896e318a670ee29
fallback 4 double @14 op point point
fallback 4 double @15 op @14 niType
fallback 4 double @16 dual @15
fallback 2 double @7 scale @4
fallback 2 double @21 scale @18
fallback 2 double @34 scale @31
fallback 2 double @46 scale @43
fallback 2 double @60 scale @57
fallback 2 double @72 scale @69
fallback 1 double @1 op noType point
fallback 1 double @2 op @1 niType
fallback 1 double @3 dual @2
fallback 1 double @4 scale @3
fallback 1 double @5 gp @4 @4
fallback 1 double @6 scale @5
fallback 1 double @8 add @7 @6
fallback 1 double @9 gp @4 @8
fallback 1 double @10 add @7 @9
fallback 1 double @11 gp @4 @10
fallback 1 double @12 add @4 @11
fallback 1 double @13 add @12 kvector0
fallback 1 double @17 apply_unit_versor @13 @16
fallback 1 double @18 scale @17
fallback 1 double @19 gp @18 @18
fallback 1 double @20 scale @19
fallback 1 double @22 add @21 @20
fallback 1 double @23 gp @18 @22
fallback 1 double @24 add @21 @23
fallback 1 double @25 gp @18 @24
fallback 1 double @26 add @18 @25
fallback 1 double @27 add @26 kvector0
fallback 1 double @28 gp @27 @13
fallback 1 double @29 apply_unit_versor @28 point
fallback 1 double @30 apply_unit_versor @28 @16
fallback 1 double @31 scale @30
fallback 1 double @32 gp @31 @31
fallback 1 double @33 scale @32
fallback 1 double @35 add @34 @33
fallback 1 double @36 gp @31 @35
fallback 1 double @37 add @34 @36
fallback 1 double @38 gp @31 @37
fallback 1 double @39 add @31 @38
fallback 1 double @40 add @39 kvector0
fallback 1 double @41 apply_unit_versor @13 point
fallback 1 double @42 op direction niType
fallback 1 double @43 scale @42
fallback 1 double @44 gp @43 @43
fallback 1 double @45 scale @44
fallback 1 double @47 add @46 @45
fallback 1 double @48 gp @43 @47
fallback 1 double @49 add @46 @48
fallback 1 double @50 gp @43 @49
fallback 1 double @51 add @43 @50
fallback 1 double @52 add @51 kvector0
fallback 1 double @53 gp @40 @52
fallback 1 double @54 gp @53 @13
fallback 1 double @55 normalize @16
fallback 1 double @56 apply_unit_versor @54 @55
fallback 1 double @57 scale @56
fallback 1 double @58 gp @57 @57
fallback 1 double @59 scale @58
fallback 1 double @61 add @60 @59
fallback 1 double @62 gp @57 @61
fallback 1 double @63 add @60 @62
fallback 1 double @64 gp @57 @63
fallback 1 double @65 add @57 @64
fallback 1 double @66 add @65 kvector0
fallback 1 double @67 gp @66 @54
fallback 1 double @68 apply_unit_versor @67 @16
fallback 1 double @69 scale @68
fallback 1 double @70 gp @69 @69
fallback 1 double @71 scale @70
fallback 1 double @73 add @72 @71
fallback 1 double @74 gp @69 @73
fallback 1 double @75 add @72 @74
fallback 1 double @76 gp @69 @75
fallback 1 double @77 add @69 @76
fallback 1 double @78 add @77 kvector0
fallback 1 double @79 gp @78 @54
fallback 1 double @80 apply_unit_versor @79 point
generic 24 double scalar e1^e2 e1^e3 e2^e3 e1^ni e2^ni e3^ni e1^e2^e3^ni
generic 12 double e1^e2 e1^e3 e2^e3 e1^ni e2^ni e3^ni
generic 7 double e1^ni e2^ni e3^ni
generic 6 double scalar e1^e2
generic 4 double none
generic 4 double e1^e2
generic 4 double scalar e3^ni
generic 4 double e1^e3 e2^e3 e1^ni e2^ni e3^ni
generic 3 double e1 e2 e3 no ni
generic 3 double e1^e3 e1^ni e3^ni
generic 3 double scalar e1^e3 e2^e3 e1^ni e2^ni e3^ni e1^e2^e3^ni
generic 3 double e1^e2 e2^e3 e2^no e1^ni e2^ni e3^ni no^ni
generic 3 double e1^e2^ni e2^e3^ni e2^no^ni
generic 2 double scalar
generic 2 double e2^e3 e2^ni
generic 2 double scalar e1^ni e2^ni e1^e2^e3^ni
generic 2 double scalar e3^ni e1^e2^e3^ni
generic 1 double scalar e1^ni e2^ni e3^ni
generic 1 double scalar e1^e3 e2^e3 e1^ni e2^ni e3^ni
generic 1 double scalar e1^e2 e1^e3 e2^e3 e1^ni e2^ni e3^ni
generic 1 double e3^no no^ni
generic 1 double e1^e3 e1^no e1^ni e3^ni no^ni
generic 1 double e1^e3^ni e1^no^ni
generic 1 double e3^no^ni
suggest function op point point
suggest function op noType point
suggest function op direction niType
end
