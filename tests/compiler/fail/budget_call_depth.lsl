// Calls nested past the limit (docs/language.md, "Limits"): a GL driver inlines every call into
// its caller, one level at a time, and the interpreter recurses per call. `main` calling f69,
// which calls f68, ... down to f0 holds 71 functions at once, over the limit of 64.
LtFloat f0(LtFloat x) { return x + 1.0; }
LtFloat f1(LtFloat x) { return f0(x) * 0.5; }
LtFloat f2(LtFloat x) { return f1(x) * 0.5; }
LtFloat f3(LtFloat x) { return f2(x) * 0.5; }
LtFloat f4(LtFloat x) { return f3(x) * 0.5; }
LtFloat f5(LtFloat x) { return f4(x) * 0.5; }
LtFloat f6(LtFloat x) { return f5(x) * 0.5; }
LtFloat f7(LtFloat x) { return f6(x) * 0.5; }
LtFloat f8(LtFloat x) { return f7(x) * 0.5; }
LtFloat f9(LtFloat x) { return f8(x) * 0.5; }
LtFloat f10(LtFloat x) { return f9(x) * 0.5; }
LtFloat f11(LtFloat x) { return f10(x) * 0.5; }
LtFloat f12(LtFloat x) { return f11(x) * 0.5; }
LtFloat f13(LtFloat x) { return f12(x) * 0.5; }
LtFloat f14(LtFloat x) { return f13(x) * 0.5; }
LtFloat f15(LtFloat x) { return f14(x) * 0.5; }
LtFloat f16(LtFloat x) { return f15(x) * 0.5; }
LtFloat f17(LtFloat x) { return f16(x) * 0.5; }
LtFloat f18(LtFloat x) { return f17(x) * 0.5; }
LtFloat f19(LtFloat x) { return f18(x) * 0.5; }
LtFloat f20(LtFloat x) { return f19(x) * 0.5; }
LtFloat f21(LtFloat x) { return f20(x) * 0.5; }
LtFloat f22(LtFloat x) { return f21(x) * 0.5; }
LtFloat f23(LtFloat x) { return f22(x) * 0.5; }
LtFloat f24(LtFloat x) { return f23(x) * 0.5; }
LtFloat f25(LtFloat x) { return f24(x) * 0.5; }
LtFloat f26(LtFloat x) { return f25(x) * 0.5; }
LtFloat f27(LtFloat x) { return f26(x) * 0.5; }
LtFloat f28(LtFloat x) { return f27(x) * 0.5; }
LtFloat f29(LtFloat x) { return f28(x) * 0.5; }
LtFloat f30(LtFloat x) { return f29(x) * 0.5; }
LtFloat f31(LtFloat x) { return f30(x) * 0.5; }
LtFloat f32(LtFloat x) { return f31(x) * 0.5; }
LtFloat f33(LtFloat x) { return f32(x) * 0.5; }
LtFloat f34(LtFloat x) { return f33(x) * 0.5; }
LtFloat f35(LtFloat x) { return f34(x) * 0.5; }
LtFloat f36(LtFloat x) { return f35(x) * 0.5; }
LtFloat f37(LtFloat x) { return f36(x) * 0.5; }
LtFloat f38(LtFloat x) { return f37(x) * 0.5; }
LtFloat f39(LtFloat x) { return f38(x) * 0.5; }
LtFloat f40(LtFloat x) { return f39(x) * 0.5; }
LtFloat f41(LtFloat x) { return f40(x) * 0.5; }
LtFloat f42(LtFloat x) { return f41(x) * 0.5; }
LtFloat f43(LtFloat x) { return f42(x) * 0.5; }
LtFloat f44(LtFloat x) { return f43(x) * 0.5; }
LtFloat f45(LtFloat x) { return f44(x) * 0.5; }
LtFloat f46(LtFloat x) { return f45(x) * 0.5; }
LtFloat f47(LtFloat x) { return f46(x) * 0.5; }
LtFloat f48(LtFloat x) { return f47(x) * 0.5; }
LtFloat f49(LtFloat x) { return f48(x) * 0.5; }
LtFloat f50(LtFloat x) { return f49(x) * 0.5; }
LtFloat f51(LtFloat x) { return f50(x) * 0.5; }
LtFloat f52(LtFloat x) { return f51(x) * 0.5; }
LtFloat f53(LtFloat x) { return f52(x) * 0.5; }
LtFloat f54(LtFloat x) { return f53(x) * 0.5; }
LtFloat f55(LtFloat x) { return f54(x) * 0.5; }
LtFloat f56(LtFloat x) { return f55(x) * 0.5; }
LtFloat f57(LtFloat x) { return f56(x) * 0.5; }
LtFloat f58(LtFloat x) { return f57(x) * 0.5; }
LtFloat f59(LtFloat x) { return f58(x) * 0.5; }
LtFloat f60(LtFloat x) { return f59(x) * 0.5; }
LtFloat f61(LtFloat x) { return f60(x) * 0.5; }
LtFloat f62(LtFloat x) { return f61(x) * 0.5; } //~ note@33: which makes this call
LtFloat f63(LtFloat x) { return f62(x) * 0.5; } //~ note@33: which makes this call
LtFloat f64(LtFloat x) { return f63(x) * 0.5; } //~ note@33: which makes this call
LtFloat f65(LtFloat x) { return f64(x) * 0.5; } //~ note@33: which makes this call
LtFloat f66(LtFloat x) { return f65(x) * 0.5; } //~ note@33: which makes this call
LtFloat f67(LtFloat x) { return f66(x) * 0.5; } //~ note@33: which makes this call
LtFloat f68(LtFloat x) { return f67(x) * 0.5; } //~ note@33: which makes this call
LtFloat f69(LtFloat x) { return f68(x) * 0.5; } //~ note@33: which makes this call
LtColor main(LtVec2 p) {
  return LtVec4(f69(p.x)); //~ error[E0502]@17: this call starts a chain of 71 functions active at once, `main` included, over the limit of 64 //~ note: a GL driver inlines every call
}
