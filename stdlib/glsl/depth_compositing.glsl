//! requires:
// Compositing by depth (docs/language.md, "Depth"): the colours sorted nearest first by their
// depths — adjacent pairs swapped only when the later one is strictly nearer, so equal depths keep
// the order written — then composited front to back with `over`.
//! function: ls_over_by_depth
void ls_depth_order(inout vec4 a, inout float da, inout vec4 b, inout float db) {
  if (db < da) {
    vec4 c = a;
    a = b;
    b = c;
    float d = da;
    da = db;
    db = d;
  }
}
vec4 ls_over_by_depth(vec4 a, float da, vec4 b, float db) {
  ls_depth_order(a, da, b, db);
  return a + (1.0 - a.a) * b;
}
vec4 ls_over_by_depth(vec4 a, float da, vec4 b, float db, vec4 c, float dc) {
  ls_depth_order(a, da, b, db);
  ls_depth_order(b, db, c, dc);
  ls_depth_order(a, da, b, db);
  return a + (1.0 - a.a) * (b + (1.0 - b.a) * c);
}
vec4 ls_over_by_depth(vec4 a, float da, vec4 b, float db, vec4 c, float dc, vec4 e, float de) {
  ls_depth_order(a, da, b, db);
  ls_depth_order(b, db, c, dc);
  ls_depth_order(c, dc, e, de);
  ls_depth_order(a, da, b, db);
  ls_depth_order(b, db, c, dc);
  ls_depth_order(a, da, b, db);
  return a + (1.0 - a.a) * (b + (1.0 - b.a) * (c + (1.0 - c.a) * e));
}
