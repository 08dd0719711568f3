// One shader for every primitive: lit when the normal is non-zero, flat colour otherwise.
struct Globals {
    view_proj: mat4x4<f32>,
    light_dir: vec4<f32>,
    eye: vec4<f32>,
};
@group(0) @binding(0) var<uniform> g: Globals;

struct VIn {
    @location(0) pos: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) color: vec4<f32>,
};
struct VOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) color: vec4<f32>,
    @location(2) world: vec3<f32>,
};

@vertex
fn vs_main(v: VIn) -> VOut {
    var o: VOut;
    o.clip = g.view_proj * vec4<f32>(v.pos, 1.0);
    o.normal = v.normal;
    o.color = v.color;
    o.world = v.pos;
    return o;
}

@fragment
fn fs_main(i: VOut) -> @location(0) vec4<f32> {
    if (length(i.normal) < 0.5) {
        return i.color;
    }
    var n = normalize(i.normal);
    let to_eye = normalize(g.eye.xyz - i.world);
    // Two-sided: geometry is drawn without culling.
    if (dot(n, to_eye) < 0.0) {
        n = -n;
    }
    let l = normalize(g.light_dir.xyz);
    let diffuse = max(dot(n, l), 0.0);
    let h = normalize(l + to_eye);
    let spec = pow(max(dot(n, h), 0.0), 40.0) * 0.2;
    let rgb = i.color.rgb * (0.4 + 0.6 * diffuse) + vec3<f32>(spec);
    return vec4<f32>(min(rgb, vec3<f32>(1.0)), i.color.a);
}
