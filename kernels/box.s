	REG	$HI
	REG	$LO
	REG	$zero
	REG	$at
	REG	$1
	REG	$2
	REG	$3
	REG	$4
	REG	$5
	REG	$6
	REG	$7
	REG	$8
	REG	$9
	REG	$10
	REG	$11
	REG	$12
	REG	$13
	REG	$14
	REG	$15
	REG	$16
	REG	$17
	REG	$18
	REG	$19
	REG	$20
	REG	$21
	REG	$22
	REG	$23
	REG	$24
	REG	$25
	REG	$26
	REG	$27
	REG	$gp
	REG	$sp
	REG	$fp
	REG	$ra
	REG	$f0
	REG	$f1
	REG	$f2
	REG	$f3
	REG	$f4
	REG	$f5
	REG	$f6
	REG	$f7
	REG	$f8
	REG	$f9
	REG	$f10
	REG	$f11
	REG	$f12
	REG	$f13
	REG	$f14
	REG	$f15
	REG	$f16
	REG	$f17
	REG	$f18
	REG	$f19
	REG	$f20
	REG	$f21
	REG	$f22
	REG	$f23
	REG	$f24
	REG	$f25
	REG	$f26
	REG	$f27
	REG	$f28
	REG	$f29
	REG	$f30
	REG	$f31
	REG	$fcc0
.TRaX_START_PREAMBLE:
	xor_m	$zero, $zero, $zero
	xor_m	$gp, $gp, $gp
	LOADIMM	$sp, 8192
	bal	$ra, .TRaX_INIT
	nop
.start:
	bal	$ra, main
	nop
	HALT
	.file	1 "runtime/trax.h"
	.file	2 "kernels/box.c"
	.file	3 "runtime/vec3.h"
	.file	4 "runtime/ray.h"
	.file	5 "runtime/box.h"
	.file	6 "runtime/shade.h"
	#@inline	1 GetCamera 2 14 37 0
	#@inline	2 camera_load 2 14 25 0
	#@inline	3 v3_load 4 42 13 2
	#@inline	4 v3_load 4 43 14 2
	#@inline	5 v3_load 4 44 11 2
	#@inline	6 v3_load 4 45 11 2
	#@inline	7 v3_load 2 15 22 0
	#@inline	8 v3_load 2 15 42 0
	#@inline	9 box_accepts_ray 2 22 13 0
	#@inline	10 ray_valid 5 44 12 9
	#@inline	11 background 2 19 25 0
	#@inline	12 v3_load 6 32 53 11
	#@inline	13 camera_ray 2 17 24 0
	#@inline	14 camera_dir 4 63 26 13
	#@inline	15 v3_scale 4 55 34 14
	#@inline	16 v3_add 4 55 19 14
	#@inline	17 v3_scale 4 55 54 14
	#@inline	18 v3_add 4 55 12 14
	#@inline	19 v3_normalize 4 63 13 13
	#@inline	20 v3_dot 3 42 87 19
	#@inline	21 v3_scale 3 42 64 19
	#@inline	22 box_interval 2 21 32 0
	#@inline	23 write_pixel 2 56 9 0
main:
trax_main:
.trax_main.0:
	.loc	1 91 44	#@in 1
	LOAD	$15, $zero, 10
	LOAD	$8, $zero, 8
	LOADIMM	$2, 2139095040
	LOADIMM	$9, 1
	.loc	3 53 57	#@in 3
	LOAD	$f1, $15, 0
	.loc	3 53 73	#@in 3
	LOAD	$f6, $15, 1
	.loc	3 53 89	#@in 3
	LOAD	$f11, $15, 2
	.loc	3 53 57	#@in 4
	LOAD	$10, $15, 12
	.loc	3 53 73	#@in 4
	LOAD	$f15, $15, 13
	.loc	3 53 89	#@in 4
	LOAD	$f7, $15, 14
	.loc	3 53 57	#@in 5
	LOAD	$11, $15, 15
	.loc	3 53 73	#@in 5
	LOAD	$12, $15, 16
	.loc	3 53 89	#@in 5
	LOAD	$f12, $15, 17
	.loc	3 53 57	#@in 6
	LOAD	$13, $15, 18
	.loc	3 53 73	#@in 6
	LOAD	$14, $15, 19
	.loc	3 53 89	#@in 6
	LOAD	$f13, $15, 20
	.loc	3 53 57	#@in 7
	LOAD	$5, $8, 0
	.loc	3 53 73	#@in 7
	LOAD	$4, $8, 1
	.loc	3 53 89	#@in 7
	LOAD	$3, $8, 2
	.loc	3 53 57	#@in 8
	LOAD	$f0, $8, 3
	.loc	3 53 73	#@in 8
	LOAD	$7, $8, 4
	.loc	3 53 89	#@in 8
	LOAD	$6, $8, 5
	.loc	2 16 20
	ATOMIC_INC	$f4, $zero
	LOAD	$25, $zero, 1
	LOAD	$f5, $zero, 4
	.loc	5 31 16	#@in 10
	sub_s	$f3, $f1, $f1
	.loc	5 31 38	#@in 10
	sub_s	$f8, $f6, $f6
	LOAD	$1, $zero, 11
	LOAD	$26, $zero, 2
	LOAD	$15, $zero, 5
	add_s	$f8, $f3, $f8
	.loc	5 31 60	#@in 10
	sub_s	$f9, $f11, $f11
	LOAD	$24, $zero, 7
	.loc	2 16 40
	mul	$27, $25, $f5
	add_s	$f5, $f8, $f9
	.loc	5 44 12	#@in 9
	c_ole_s	$zero, $2
	.loc	2 25 26
	sub_s	$f18, $5, $f1
	.loc	2 25 58
	sub_s	$f17, $f0, $f1
	.loc	2 26 26
	sub_s	$f19, $4, $f6
	.loc	2 26 58
	sub_s	$f16, $7, $f6
	.loc	2 27 26
	sub_s	$3, $3, $f11
	.loc	2 27 58
	sub_s	$4, $6, $f11
	LOADIMM	$5, 3
	.loc	2 38 21
	LOADIMM	$6, 0
	LOADIMM	$7, 1056964608
	LOADIMM	$f0, 1065353216
	LOADIMM	$f2, 1065353219
	LOADIMM	$f3, -8388608
	.loc	5 32 59	#@in 10
	LOADIMM	$f10, 2147483647
	LOADIMM	$f8, 5
	LOADIMM	$f9, 4
	LOADIMM	$f14, 1073741824
	move	$16, $9
	.loc	2 16 40
	slt	$18, $f4, $27
	beqz	$18, .trax_main.32
	.loc	5 44 12	#@in 9
	movf	$16, $zero, $fcc0
.trax_main.3:
	.loc	2 17 40
	div	$zero, $f4, $25
	.loc	3 53 57	#@in 12
	LOAD	$19, $1, 0
	.loc	3 53 73	#@in 12
	LOAD	$18, $1, 1
	.loc	3 53 89	#@in 12
	LOAD	$17, $1, 2
	.loc	2 17 40
	mfhi	$22
	.loc	4 53 17	#@in 14
	cvt_s_w	$22, $22
	.loc	2 17 52
	mflo	$20
	add_s	$23, $22, $7
	.loc	4 54 17	#@in 14
	cvt_s_w	$20, $20
	mul_s	$23, $23, $f14
	add_s	$20, $20, $7
	mul_s	$fp, $23, $26
	mul_s	$21, $20, $f14
	sub_s	$20, $fp, $f0
	.loc	4 54 16	#@in 14
	mul_s	$21, $21, $15
	.loc	3 25 72	#@in 15
	mul_s	$f21, $11, $20
	sub_s	$22, $21, $f0
	.loc	3 25 81	#@in 15
	mul_s	$fp, $12, $20
	.loc	3 22 76	#@in 16
	add_s	$21, $10, $f21
	.loc	3 25 72	#@in 17
	mul_s	$23, $13, $22
	.loc	3 22 87	#@in 16
	add_s	$fp, $f15, $fp
	.loc	3 25 81	#@in 17
	mul_s	$f20, $14, $22
	.loc	3 25 90	#@in 15
	mul_s	$f21, $f12, $20
	.loc	3 22 76	#@in 18
	add_s	$20, $21, $23
	.loc	3 22 87	#@in 18
	add_s	$21, $fp, $f20
	.loc	3 22 98	#@in 16
	add_s	$23, $f7, $f21
	.loc	3 25 90	#@in 17
	mul_s	$fp, $f13, $22
	.loc	3 27 67	#@in 20
	mul_s	$22, $20, $20
	.loc	3 27 79	#@in 20
	mul_s	$f20, $21, $21
	.loc	3 22 98	#@in 18
	add_s	$fp, $23, $fp
	.loc	3 27 67	#@in 20
	add_s	$22, $22, $f20
	.loc	3 27 91	#@in 20
	mul_s	$23, $fp, $fp
	.loc	3 27 67	#@in 20
	add_s	$22, $22, $23
	FPINVSQRT	$f21, $22
	.loc	3 25 72	#@in 21
	mul_s	$20, $20, $f21
	.loc	3 25 81	#@in 21
	mul_s	$f20, $21, $f21
	FPINV	$23, $20
	FPINV	$22, $f20
	.loc	3 25 90	#@in 21
	mul_s	$f26, $fp, $f21
	.loc	5 31 82	#@in 10
	sub_s	$fp, $20, $20
	FPINV	$21, $f26
	add_s	$f21, $f5, $fp
	.loc	5 31 104	#@in 10
	sub_s	$f22, $f20, $f20
	.loc	5 31 126	#@in 10
	sub_s	$fp, $f26, $f26
	add_s	$f21, $f21, $f22
	c_olt_s	$23, $zero
	move	$f22, $6
	movt	$f22, $5, $fcc0
	c_olt_s	$22, $zero
	move	$f23, $6
	movt	$f23, $5, $fcc0
	c_olt_s	$21, $zero
	move	$f24, $6
	movt	$f24, $5, $fcc0
	subu	$f27, $5, $f22
	subu	$f30, $f9, $f23
	subu	$f25, $f8, $f24
	.loc	5 71 17	#@in 22
	addu	$f28, $8, $f22
	.loc	5 71 59	#@in 22
	addu	$f27, $8, $f27
	addu	$f29, $8, $f23
	.loc	5 72 63	#@in 22
	addu	$f22, $8, $f30
	addu	$f30, $8, $f24
	.loc	5 73 63	#@in 22
	addu	$f31, $8, $f25
	.loc	5 71 17	#@in 22
	LOAD	$f24, $f28, 0
	.loc	5 71 59	#@in 22
	LOAD	$f25, $f27, 0
	.loc	5 72 17	#@in 22
	LOAD	$f23, $f29, 1
	.loc	5 72 63	#@in 22
	LOAD	$f28, $f22, 0
	.loc	5 73 17	#@in 22
	LOAD	$f22, $f30, 2
	.loc	5 73 63	#@in 22
	LOAD	$f27, $f31, 0
	add_s	$fp, $f21, $fp
	.loc	5 32 12	#@in 10
	c_eq_s	$fp, $zero
	bc1f	.trax_main.6
	move	$fp, $6
.trax_main.5:
	.loc	5 32 25	#@in 10
	and_m	$fp, $20, $f10
	.loc	5 32 42	#@in 10
	and_m	$f21, $f20, $f10
	.loc	5 32 25	#@in 10
	add_s	$fp, $fp, $f21
	.loc	5 32 59	#@in 10
	and_m	$f21, $f26, $f10
	.loc	5 32 25	#@in 10
	add_s	$fp, $fp, $f21
	c_olt_s	$zero, $fp
	move	$fp, $9
	movf	$fp, $zero, $fcc0
.trax_main.6:
	move	$f21, $16
	movz	$f21, $6, $fp
	.loc	2 22 13
	beqz	$f21, .trax_main.29
	.loc	5 71 59	#@in 22
	sub_s	$f21, $f25, $f1
.trax_main.8:
	.loc	5 72 63	#@in 22
	sub_s	$f25, $f28, $f6
	.loc	5 71 17	#@in 22
	sub_s	$fp, $f24, $f1
	.loc	5 73 63	#@in 22
	sub_s	$f24, $f27, $f11
	.loc	5 71 58	#@in 22
	mul_s	$f27, $f21, $23
	.loc	5 72 17	#@in 22
	sub_s	$f21, $f23, $f6
	.loc	5 72 62	#@in 22
	mul_s	$f23, $f25, $22
	.loc	5 73 17	#@in 22
	sub_s	$f25, $f22, $f11
	.loc	5 71 16	#@in 22
	mul_s	$f22, $fp, $23
	.loc	5 73 62	#@in 22
	mul_s	$fp, $f24, $21
	mul_s	$f24, $f27, $f2
	.loc	5 72 16	#@in 22
	mul_s	$f21, $f21, $22
	mul_s	$f27, $f23, $f2
	.loc	5 73 16	#@in 22
	mul_s	$f23, $f25, $21
	FPMAX	$f25, $f22, $f3
	mul_s	$fp, $fp, $f2
	FPMIN	$f22, $f24, $2
	.loc	5 75 20	#@in 22
	FPMAX	$f28, $f21, $f25
	.loc	5 76 20	#@in 22
	FPMIN	$f21, $f27, $f22
	.loc	5 75 12	#@in 22
	FPMAX	$f27, $f23, $f28
	.loc	5 76 12	#@in 22
	FPMIN	$fp, $fp, $f21
	.loc	2 22 49
	c_ole_s	$f27, $fp
	bc1f	.trax_main.29
	.loc	2 22 72
	c_ole_s	$zero, $fp
.trax_main.10:
	bc1f	.trax_main.29
	.loc	2 32 18
	c_olt_s	$f27, $zero
.trax_main.12:
	mul_s	$17, $f18, $23
	mul_s	$18, $f17, $23
	mul_s	$19, $f19, $22
	bc1t	.trax_main.21
	mul_s	$22, $f16, $22
.trax_main.13:
	.loc	2 28 24
	FPMIN	$18, $17, $18
	.loc	2 28 44
	FPMIN	$17, $19, $22
	.loc	2 33 27
	c_ole_s	$17, $18
	bc1f	.trax_main.18
	.loc	2 27 25
	mul_s	$19, $3, $21
.trax_main.15:
	.loc	2 27 57
	mul_s	$22, $4, $21
	.loc	2 28 64
	FPMIN	$19, $19, $22
	.loc	2 33 39
	c_ole_s	$19, $18
	bc1f	.trax_main.18
	c_olt_s	$f27, $zero
.trax_main.17:
	move	$17, $f0
	movt	$17, $7, $fcc0
	c_olt_s	$zero, $20
	move	$18, $f0
	movt	$18, $7, $fcc0
	.loc	2 35 28
	mul_s	$19, $17, $18
	move	$17, $6
	.loc	2 35 21
	j	.trax_main.29
	move	$18, $6
.trax_main.18:
	mul_s	$18, $3, $21
	mul_s	$19, $4, $21
	c_olt_s	$f27, $zero
	FPMIN	$19, $18, $19
	move	$18, $f0
	movt	$18, $7, $fcc0
	.loc	2 36 34
	c_ole_s	$19, $17
	bc1f	.trax_main.20
	c_olt_s	$zero, $f20
.trax_main.19:
	move	$17, $f0
	movt	$17, $7, $fcc0
	.loc	2 38 34
	mul_s	$18, $18, $17
	move	$17, $6
	.loc	2 38 21
	j	.trax_main.29
	move	$19, $6
.trax_main.20:
	c_olt_s	$zero, $f26
	move	$17, $f0
	movt	$17, $7, $fcc0
	.loc	2 41 40
	mul_s	$17, $18, $17
	move	$18, $6
	.loc	2 41 21
	j	.trax_main.29
	move	$19, $6
.trax_main.21:
	.loc	2 29 24
	FPMAX	$17, $17, $18
	.loc	2 29 44
	FPMAX	$f28, $19, $22
	.loc	2 44 27
	c_ole_s	$17, $f28
	bc1f	.trax_main.26
	mul_s	$18, $3, $21
.trax_main.23:
	mul_s	$19, $4, $21
	.loc	2 29 64
	FPMAX	$18, $18, $19
	.loc	2 44 39
	c_ole_s	$17, $18
	bc1f	.trax_main.26
	c_olt_s	$f27, $zero
.trax_main.25:
	move	$17, $f0
	movt	$17, $7, $fcc0
	c_olt_s	$zero, $20
	move	$18, $7
	movt	$18, $f0, $fcc0
	.loc	2 46 28
	mul_s	$19, $17, $18
	move	$17, $6
	.loc	2 46 21
	j	.trax_main.29
	move	$18, $6
.trax_main.26:
	mul_s	$17, $3, $21
	mul_s	$18, $4, $21
	c_olt_s	$f27, $zero
	FPMAX	$18, $17, $18
	move	$17, $f0
	movt	$17, $7, $fcc0
	.loc	2 47 34
	c_ole_s	$f28, $18
	bc1f	.trax_main.28
	c_olt_s	$zero, $f20
.trax_main.27:
	move	$18, $7
	movt	$18, $f0, $fcc0
	.loc	2 49 34
	mul_s	$18, $17, $18
	move	$17, $6
	.loc	2 49 21
	j	.trax_main.29
	move	$19, $6
.trax_main.28:
	c_olt_s	$zero, $f26
	move	$18, $7
	movt	$18, $f0, $fcc0
	.loc	2 52 40
	mul_s	$17, $17, $18
	move	$18, $6
	move	$19, $6
.trax_main.29:
	mul	$f4, $f4, $5
	.loc	3 58 13	#@in 23
	addu	$f4, $24, $f4
	.loc	3 59 5	#@in 23
	STORE	$f4, $19, 0
	.loc	3 60 5	#@in 23
	STORE	$f4, $18, 1
	.loc	3 61 5	#@in 23
	STORE	$f4, $17, 2
	.loc	2 16 59
	ATOMIC_INC	$f4, $zero
	.loc	2 16 40
	slt	$f21, $f4, $27
	bnez	$f21, .trax_main.3
	nop
.trax_main.32:
	jr	$ra
	nop
.TRaX_INIT:
