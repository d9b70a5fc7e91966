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
	.file	1 "kernels/box.c"
	.file	2 "runtime/trax.h"
	.file	3 "runtime/shade.h"
	.file	4 "runtime/vec3.h"
	.file	5 "runtime/ray.h"
	.file	6 "runtime/box.h"
	#@inline	1 GetCamera 1 14 37 0
	#@inline	2 GetBVH 1 12 75 0
	#@inline	3 background 1 19 25 0
	#@inline	4 GetXRes 1 12 16 0
	#@inline	5 camera_load 1 14 25 0
	#@inline	6 v3_load 5 42 13 5
	#@inline	7 GetYRes 1 12 34 0
	#@inline	8 box_accepts_ray 1 22 13 0
	#@inline	9 ray_valid 6 44 12 8
	#@inline	10 v3_load 1 15 22 0
	#@inline	11 v3_load 1 15 42 0
	#@inline	12 v3_load 5 43 14 5
	#@inline	13 v3_load 5 44 11 5
	#@inline	14 GetInvXRes 1 13 19 0
	#@inline	15 v3_load 5 45 11 5
	#@inline	16 GetInvYRes 1 13 41 0
	#@inline	17 v3_load 3 32 53 3
	#@inline	18 GetFrameBuffer 1 12 50 0
	#@inline	19 camera_ray 1 17 24 0
	#@inline	20 camera_dir 5 63 26 19
	#@inline	21 v3_scale 5 55 34 20
	#@inline	22 v3_add 5 55 19 20
	#@inline	23 v3_scale 5 55 54 20
	#@inline	24 v3_add 5 55 12 20
	#@inline	25 v3_normalize 5 63 13 19
	#@inline	26 v3_dot 4 42 87 25
	#@inline	27 v3_scale 4 42 64 25
	#@inline	28 box_interval 1 21 32 0
	#@inline	29 write_pixel 1 56 9 0
main:
trax_main:
.trax_main.0:
	.loc	1 16 20
	ATOMIC_INC	$9, $zero
	.loc	2 91 44	#@in 1
	LOAD	$2, $zero, 10
	.loc	2 89 41	#@in 2
	LOAD	$f1, $zero, 8
	.loc	3 32 61	#@in 3
	LOAD	$3, $zero, 11
	.loc	2 84 42	#@in 4
	LOAD	$8, $zero, 1
	.loc	4 53 57	#@in 6
	LOAD	$f2, $2, 0
	.loc	4 53 73	#@in 6
	LOAD	$f11, $2, 1
	.loc	4 53 89	#@in 6
	LOAD	$10, $2, 2
	.loc	2 85 42	#@in 7
	LOAD	$5, $zero, 4
	.loc	6 31 16	#@in 9
	sub_s	$15, $f2, $f2
	.loc	6 31 38	#@in 9
	sub_s	$25, $f11, $f11
	.loc	4 53 57	#@in 10
	LOAD	$7, $f1, 0
	.loc	4 53 57	#@in 11
	LOAD	$f0, $f1, 3
	.loc	4 53 73	#@in 10
	LOAD	$f3, $f1, 1
	.loc	4 53 73	#@in 11
	LOAD	$f4, $f1, 4
	.loc	4 53 89	#@in 10
	LOAD	$f5, $f1, 2
	.loc	4 53 89	#@in 11
	LOAD	$f6, $f1, 5
	add_s	$6, $15, $25
	.loc	6 31 60	#@in 9
	sub_s	$f7, $10, $10
	.loc	4 53 57	#@in 12
	LOAD	$11, $2, 12
	.loc	4 53 57	#@in 13
	LOAD	$12, $2, 15
	.loc	2 86 47	#@in 14
	LOAD	$13, $zero, 2
	.loc	4 53 57	#@in 15
	LOAD	$14, $2, 18
	.loc	2 87 47	#@in 16
	LOAD	$15, $zero, 5
	.loc	4 53 73	#@in 12
	LOAD	$24, $2, 13
	.loc	4 53 73	#@in 13
	LOAD	$25, $2, 16
	.loc	4 53 73	#@in 15
	LOAD	$26, $2, 19
	.loc	4 53 89	#@in 12
	LOAD	$27, $2, 14
	.loc	4 53 89	#@in 13
	LOAD	$1, $2, 17
	.loc	4 53 89	#@in 15
	LOAD	$2, $2, 20
	.loc	4 53 57	#@in 17
	LOAD	$f13, $3, 0
	.loc	4 53 73	#@in 17
	LOAD	$f15, $3, 1
	.loc	4 53 89	#@in 17
	LOAD	$f17, $3, 2
	.loc	2 88 49	#@in 18
	LOAD	$3, $zero, 7
	LOADIMM	$4, 2139095040
	LOADIMM	$f8, 1
	.loc	1 16 40
	mul	$5, $8, $5
	add_s	$6, $6, $f7
	.loc	6 44 12	#@in 8
	c_ole_s	$zero, $4
	.loc	1 25 26
	sub_s	$7, $7, $f2
	.loc	1 25 58
	sub_s	$f0, $f0, $f2
	.loc	1 26 26
	sub_s	$f3, $f3, $f11
	.loc	1 26 58
	sub_s	$f19, $f4, $f11
	.loc	1 27 26
	sub_s	$f4, $f5, $10
	.loc	1 27 58
	sub_s	$f5, $f6, $10
	LOADIMM	$f6, 3
	.loc	1 38 21
	LOADIMM	$f7, 0
	LOADIMM	$f9, 1056964608
	LOADIMM	$f10, 1065353216
	LOADIMM	$f12, 1065353219
	LOADIMM	$f14, 4
	LOADIMM	$f16, 5
	LOADIMM	$f18, -8388608
	.loc	6 32 59	#@in 9
	LOADIMM	$f21, 2147483647
	LOADIMM	$16, 1073741824
	move	$22, $f8
	.loc	1 16 40
	slt	$20, $9, $5
	beqz	$20, .trax_main.32
	.loc	6 44 12	#@in 8
	movf	$22, $zero, $fcc0
.trax_main.3:
	.loc	1 17 40
	div	$zero, $9, $8
.trax_main.3.d:
	mfhi	$23
	.loc	5 53 17	#@in 20
	cvt_s_w	$23, $23
	.loc	1 17 52
	mflo	$17
	add_s	$23, $23, $f9
	.loc	5 54 17	#@in 20
	cvt_s_w	$17, $17
	mul_s	$23, $23, $16
	add_s	$17, $17, $f9
	mul_s	$fp, $23, $13
	mul_s	$18, $17, $16
	sub_s	$17, $fp, $f10
	.loc	5 54 16	#@in 20
	mul_s	$18, $18, $15
	.loc	4 25 72	#@in 21
	mul_s	$f22, $12, $17
	sub_s	$19, $18, $f10
	.loc	4 25 81	#@in 21
	mul_s	$21, $25, $17
	.loc	4 22 76	#@in 22
	add_s	$18, $11, $f22
	.loc	4 25 72	#@in 23
	mul_s	$20, $14, $19
	.loc	4 22 87	#@in 22
	add_s	$21, $24, $21
	.loc	4 25 81	#@in 23
	mul_s	$23, $26, $19
	.loc	4 25 90	#@in 21
	mul_s	$fp, $1, $17
	.loc	4 22 76	#@in 24
	add_s	$17, $18, $20
	.loc	4 22 87	#@in 24
	add_s	$18, $21, $23
	.loc	4 22 98	#@in 22
	add_s	$20, $27, $fp
	.loc	4 25 90	#@in 23
	mul_s	$19, $2, $19
	.loc	4 27 67	#@in 26
	mul_s	$21, $17, $17
	.loc	4 27 79	#@in 26
	mul_s	$23, $18, $18
	.loc	4 22 98	#@in 24
	add_s	$19, $20, $19
	.loc	4 27 67	#@in 26
	add_s	$20, $21, $23
	.loc	4 27 91	#@in 26
	mul_s	$21, $19, $19
	.loc	4 27 67	#@in 26
	add_s	$20, $20, $21
	FPINVSQRT	$20, $20
	.loc	4 25 72	#@in 27
	mul_s	$17, $17, $20
	.loc	4 25 81	#@in 27
	mul_s	$f20, $18, $20
	.loc	6 31 82	#@in 9
	sub_s	$21, $17, $17
	.loc	6 31 104	#@in 9
	sub_s	$18, $f20, $f20
	add_s	$21, $6, $21
	.loc	4 25 90	#@in 27
	mul_s	$f27, $19, $20
	add_s	$18, $21, $18
	.loc	6 31 126	#@in 9
	sub_s	$19, $f27, $f27
	add_s	$18, $18, $19
	.loc	6 32 12	#@in 9
	c_eq_s	$18, $zero
	bc1f	.trax_main.6
	move	$fp, $f7
.trax_main.5:
	.loc	6 32 25	#@in 9
	and_m	$18, $17, $f21
	.loc	6 32 42	#@in 9
	and_m	$19, $f20, $f21
	.loc	6 32 25	#@in 9
	add_s	$18, $18, $19
	.loc	6 32 59	#@in 9
	and_m	$19, $f27, $f21
	.loc	6 32 25	#@in 9
	add_s	$18, $18, $19
	c_olt_s	$zero, $18
	move	$fp, $f8
	movf	$fp, $zero, $fcc0
.trax_main.6:
	move	$18, $22
	movz	$18, $f7, $fp
	.loc	1 22 13
	bnez	$18, .trax_main.8.d
	FPINV	$18, $f27
.trax_main.7:
	move	$17, $f17
	move	$18, $f15
	j	.trax_main.29
	move	$f29, $f13
.trax_main.8:
	FPINV	$18, $f27
.trax_main.8.d:
	FPINV	$f22, $f20
	FPINV	$f24, $17
	c_olt_s	$18, $zero
	move	$19, $f7
	movt	$19, $f6, $fcc0
	c_olt_s	$f22, $zero
	move	$20, $f7
	movt	$20, $f6, $fcc0
	c_olt_s	$f24, $zero
	move	$23, $f7
	movt	$23, $f6, $fcc0
	subu	$fp, $f6, $23
	subu	$21, $f14, $20
	.loc	6 71 59	#@in 28
	addu	$fp, $f1, $fp
	subu	$f23, $f16, $19
	.loc	6 72 63	#@in 28
	addu	$f25, $f1, $21
	.loc	6 71 59	#@in 28
	LOAD	$21, $fp, 0
	.loc	6 71 17	#@in 28
	addu	$fp, $f1, $23
	.loc	6 73 63	#@in 28
	addu	$f26, $f1, $f23
	.loc	6 72 63	#@in 28
	LOAD	$23, $f25, 0
	addu	$f25, $f1, $20
	.loc	6 71 17	#@in 28
	LOAD	$f23, $fp, 0
	.loc	6 73 63	#@in 28
	LOAD	$20, $f26, 0
	addu	$f31, $f1, $19
	.loc	6 72 17	#@in 28
	LOAD	$f28, $f25, 1
	.loc	6 73 17	#@in 28
	LOAD	$19, $f31, 2
	.loc	6 71 59	#@in 28
	sub_s	$fp, $21, $f2
	.loc	6 72 63	#@in 28
	sub_s	$21, $23, $f11
	.loc	6 71 17	#@in 28
	sub_s	$f29, $f23, $f2
	.loc	6 73 63	#@in 28
	sub_s	$23, $20, $10
	.loc	6 71 58	#@in 28
	mul_s	$f25, $fp, $f24
	.loc	6 72 17	#@in 28
	sub_s	$20, $f28, $f11
	.loc	6 72 62	#@in 28
	mul_s	$fp, $21, $f22
	.loc	6 73 17	#@in 28
	sub_s	$19, $19, $10
	.loc	6 71 16	#@in 28
	mul_s	$21, $f29, $f24
	.loc	6 73 62	#@in 28
	mul_s	$f23, $23, $18
	mul_s	$23, $f25, $f12
	.loc	6 72 16	#@in 28
	mul_s	$20, $20, $f22
	mul_s	$fp, $fp, $f12
	.loc	6 73 16	#@in 28
	mul_s	$19, $19, $18
	FPMAX	$f25, $21, $f18
	mul_s	$21, $f23, $f12
	FPMIN	$23, $23, $4
	.loc	6 75 20	#@in 28
	FPMAX	$20, $20, $f25
	.loc	6 76 20	#@in 28
	FPMIN	$23, $fp, $23
	.loc	6 75 12	#@in 28
	FPMAX	$f28, $19, $20
	.loc	6 76 12	#@in 28
	FPMIN	$19, $21, $23
	.loc	1 22 49
	c_ole_s	$f28, $19
	bc1t	.trax_main.10.d
	.loc	1 22 72
	c_ole_s	$zero, $19
.trax_main.9:
	move	$17, $f17
	move	$18, $f15
	.loc	1 22 49
	j	.trax_main.29
	move	$f29, $f13
.trax_main.10:
	.loc	1 22 72
	c_ole_s	$zero, $19
.trax_main.10.d:
	bc1t	.trax_main.12.d
	mul_s	$19, $7, $f24
.trax_main.11:
	move	$17, $f17
	move	$18, $f15
	j	.trax_main.29
	move	$f29, $f13
.trax_main.12:
	mul_s	$19, $7, $f24
.trax_main.12.d:
	mul_s	$20, $f0, $f24
	mul_s	$21, $f3, $f22
	.loc	1 32 18
	c_olt_s	$f28, $zero
	bc1t	.trax_main.21
	mul_s	$23, $f19, $f22
.trax_main.13:
	.loc	1 28 24
	FPMIN	$20, $19, $20
	.loc	1 28 44
	FPMIN	$19, $21, $23
	.loc	1 33 27
	c_ole_s	$19, $20
	bc1f	.trax_main.18
	.loc	1 27 25
	mul_s	$21, $f4, $18
.trax_main.15:
	.loc	1 27 57
	mul_s	$23, $f5, $18
	.loc	1 28 64
	FPMIN	$21, $21, $23
	.loc	1 33 39
	c_ole_s	$21, $20
	bc1f	.trax_main.18
	c_olt_s	$f28, $zero
.trax_main.17:
	move	$18, $f10
	movt	$18, $f9, $fcc0
	c_olt_s	$zero, $17
	move	$17, $f10
	movt	$17, $f9, $fcc0
	.loc	1 35 28
	mul_s	$f29, $18, $17
	move	$17, $f7
	.loc	1 35 21
	j	.trax_main.29
	move	$18, $f7
.trax_main.18:
	mul_s	$17, $f4, $18
	mul_s	$18, $f5, $18
	c_olt_s	$f28, $zero
	FPMIN	$18, $17, $18
	move	$17, $f10
	movt	$17, $f9, $fcc0
	.loc	1 36 34
	c_ole_s	$18, $19
	bc1f	.trax_main.20
	c_olt_s	$zero, $f20
.trax_main.19:
	move	$18, $f10
	movt	$18, $f9, $fcc0
	.loc	1 38 34
	mul_s	$18, $17, $18
	move	$17, $f7
	.loc	1 38 21
	j	.trax_main.29
	move	$f29, $f7
.trax_main.20:
	c_olt_s	$zero, $f27
	move	$18, $f10
	movt	$18, $f9, $fcc0
	.loc	1 41 40
	mul_s	$17, $17, $18
	move	$18, $f7
	.loc	1 41 21
	j	.trax_main.29
	move	$f29, $f7
.trax_main.21:
	.loc	1 29 24
	FPMAX	$19, $19, $20
	.loc	1 29 44
	FPMAX	$f29, $21, $23
	.loc	1 44 27
	c_ole_s	$19, $f29
	bc1f	.trax_main.26
	mul_s	$20, $f4, $18
.trax_main.23:
	mul_s	$21, $f5, $18
	.loc	1 29 64
	FPMAX	$20, $20, $21
	.loc	1 44 39
	c_ole_s	$19, $20
	bc1f	.trax_main.26
	c_olt_s	$f28, $zero
.trax_main.25:
	move	$18, $f10
	movt	$18, $f9, $fcc0
	c_olt_s	$zero, $17
	move	$17, $f9
	movt	$17, $f10, $fcc0
	.loc	1 46 28
	mul_s	$f29, $18, $17
	move	$17, $f7
	.loc	1 46 21
	j	.trax_main.29
	move	$18, $f7
.trax_main.26:
	mul_s	$17, $f4, $18
	mul_s	$18, $f5, $18
	c_olt_s	$f28, $zero
	FPMAX	$18, $17, $18
	move	$17, $f10
	movt	$17, $f9, $fcc0
	.loc	1 47 34
	c_ole_s	$f29, $18
	bc1f	.trax_main.28
	c_olt_s	$zero, $f20
.trax_main.27:
	move	$18, $f9
	movt	$18, $f10, $fcc0
	.loc	1 49 34
	mul_s	$18, $17, $18
	move	$17, $f7
	.loc	1 49 21
	j	.trax_main.29
	move	$f29, $f7
.trax_main.28:
	c_olt_s	$zero, $f27
	move	$18, $f9
	movt	$18, $f10, $fcc0
	.loc	1 52 40
	mul_s	$17, $17, $18
	move	$18, $f7
	move	$f29, $f7
.trax_main.29:
	mul	$9, $9, $f6
	.loc	4 58 13	#@in 29
	addu	$9, $3, $9
	.loc	4 59 5	#@in 29
	STORE	$9, $f29, 0
	.loc	4 60 5	#@in 29
	STORE	$9, $18, 1
	.loc	4 61 5	#@in 29
	STORE	$9, $17, 2
	.loc	1 16 59
	ATOMIC_INC	$9, $zero
	.loc	1 16 40
	slt	$f22, $9, $5
	bnez	$f22, .trax_main.3.d
	.loc	1 17 40
	div	$zero, $9, $8
.trax_main.32:
	.loc	1 16 40
	jr	$ra
	nop
.TRaX_INIT:
