// Design metadata is checked against the uniform it describes: known names, their types, sane ranges.
uniform LtFloat focus = 1.0 [[ float min = 0, float max = 4, float step = 0.01, string label = "Focus", string help = "Plane in focus" ]];
uniform LtColor tint = LtVec4(1, 0.5, 0.25, 1) [[ string label = "Tint" ]];
uniform LtVec3 albedo = LtVec3(0.5) [[ string widget = "color" ]];
uniform LtInt samples = 16 [[ int min = 1, int max = 256, string widget = "slider" ]];
uniform LtBool enabled = true [[ string label = "Enabled" ]];
uniform LtFloat a = 1.0 [[ float mn = 0 ]]; //~ error[E0319]@34: unknown metadata `mn`; did you mean `min`?
uniform LtFloat b = 1.0 [[ string min = "0" ]]; //~ error[E0319]@28: `min` is a number: write `float min`
uniform LtFloat c = 1.0 [[ float label = 2 ]]; //~ error[E0319]@28: `label` is a string
uniform LtFloat d = 1.0 [[ float max = "high" ]]; //~ error[E0319]@40: `max` must be a number
uniform LtFloat e = 1.0 [[ string label = true ]]; //~ error[E0319]@43: `label` must be a string
uniform LtFloat f = 1.0 [[ int min = 0.5 ]]; //~ error[E0319]@38: `int min` must be an integer, found 0.5
uniform LtInt g = 1 [[ float max = 2.5 ]]; //~ error[E0319]@36: `g` is LtInt, so `max` must be a whole number, found 2.5
uniform LtBool h = true [[ float min = 0 ]]; //~ error[E0319]@34: `min` applies to numbers and vectors of numbers, and `h` is LtBool
uniform LtFloat i = 1.0 [[ float min = 2, float max = 1 ]]; //~ error[E0319]@55: `max` (1) is less than `min` (2) //~ note@40: `min` given here
uniform LtFloat j = 1.0 [[ float step = 0 ]]; //~ error[E0319]@41: `step` must be positive, found 0
uniform LtFloat k = 1.0 [[ string widget = "knob" ]]; //~ error[E0319]@44: unknown widget "knob" (known: "slider", "number", "color")
uniform LtFloat l = 1.0 [[ string widget = "color" ]]; //~ error[E0319]@44: a colour is an LtVec3 or an LtVec4, and `l` is LtFloat
uniform LtBool m = true [[ string widget = "number" ]]; //~ error[E0319]@44: a number shows numbers, and `m` is LtBool
uniform LtFloat n = 1.0 [[ string widget = "slider", float min = 0 ]]; //~ error[E0319]@44: a slider needs both `min` and `max`
uniform LtFloat o = 1.0 [[ string label = "O", string label = "P" ]]; //~ error[E0319]@55: metadata `label` is given twice //~ note@35: first given here
uniform LtFloat p = 5.0 [[ float min = 0, float max = 1 ]]; //~ warning[W0002]@25: the default of `p` (5) is above its `max` (1)

LtColor main(LtVec2 currentPixel) {
  return tint * focus * LtFloat(samples) + LtVec4(albedo, 0) + (enabled ? LtVec4(0) : LtVec4(1));
}
