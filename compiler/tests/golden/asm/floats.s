	.file	1 "tests/golden/asm/floats.c"
	#@inline	1 pick 1 23 17 0
	#@inline	2 shape 1 24 17 0
	#@inline	3 to_uint 1 25 34 0
	#@inline	4 to_int 1 25 17 0
	#@inline	5 from_int 1 26 52 0
	#@inline	6 from_uint 1 26 17 0
main:
trax_main:
.trax_main.0:
	.loc	1 22 15
	LOAD	$f11, $zero, 1
	.loc	1 22 32
	LOAD	$f3, $zero, 2
	.loc	1 9 14	#@in 1
	c_eq_s	$f11, $f3
	bc1f	.trax_main.5
	FPMIN	$12, $f11, $f3
.trax_main.2:
	.loc	1 11 12	#@in 1
	c_ole_s	$f3, $f11
	bc1t	.trax_main.5
	.loc	1 11 21	#@in 1
	FPINVSQRT	$12, $f11
.trax_main.4:
	.loc	1 11 34	#@in 1
	FPINV	$12, $f3
.trax_main.5:
	.loc	1 14 71	#@in 2
	FPSQRT	$8, $f3
	.loc	1 16 36	#@in 3
	LOADIMM	$f14, 1325400064
	.loc	1 15 30	#@in 4
	LOADIMM	$10, 2147483647
	trunc_w_s	$f12, $f11
	c_ole_s	$f14, $f11
	movt	$f12, $10, $fcc0
	.loc	1 16 36	#@in 3
	sub_s	$9, $f3, $f14
	.loc	1 15 30	#@in 4
	c_eq_s	$f11, $f11
	.loc	1 16 36	#@in 3
	LOADIMM	$13, -2147483648
	.loc	1 15 30	#@in 4
	movf	$f12, $zero, $fcc0
	.loc	1 16 36	#@in 3
	trunc_w_s	$14, $9
	.loc	1 14 61	#@in 2
	sub_s	$11, $f11, $f3
	.loc	1 16 36	#@in 3
	trunc_w_s	$9, $f3
	xor_m	$13, $14, $13
	c_olt_s	$f3, $f14
	movf	$9, $13, $fcc0
	FPMIN	$13, $f11, $f3
	.loc	1 14 55	#@in 2
	and_m	$10, $11, $10
	.loc	1 16 36	#@in 3
	c_olt_s	$f3, $zero
	LOADIMM	$11, 1333788672
	.loc	1 14 40	#@in 2
	FPMAX	$13, $13, $10
	.loc	1 16 36	#@in 3
	movt	$9, $zero, $fcc0
	LOADIMM	$10, -1
	.loc	1 14 40	#@in 2
	add_s	$13, $13, $8
	.loc	1 16 36	#@in 3
	c_ole_s	$11, $f3
	.loc	1 23 5
	PRINT	$12
	.loc	1 16 36	#@in 3
	movt	$9, $10, $fcc0
	.loc	1 24 5
	PRINT	$13
	.loc	1 25 17
	addu	$8, $f12, $9
	.loc	1 25 5
	PRINT	$8
	LOAD	$8, $zero, 3
	LOAD	$10, $zero, 4
	.loc	1 18 32	#@in 5
	LOADIMM	$9, 1056964608
	.loc	1 17 38	#@in 6
	srl_m	$11, $8, 1
	andi	$12, $8, 1
	or_m	$11, $11, $12
	cvt_s_w	$11, $11
	add_s	$11, $11, $11
	.loc	1 18 32	#@in 5
	cvt_s_w	$13, $10
	.loc	1 17 38	#@in 6
	cvt_s_w	$10, $8
	slt	$12, $8, $zero
	.loc	1 18 32	#@in 5
	mul_s	$8, $13, $9
	.loc	1 17 38	#@in 6
	movn	$10, $11, $12
	.loc	1 26 17
	add_s	$8, $10, $8
	.loc	1 26 5
	PRINT	$8
	jr	$ra
	nop
.TRaX_INIT:
