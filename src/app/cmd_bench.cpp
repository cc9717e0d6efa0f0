// `wrinkle bench`: GPU time per frame of each mode after warm-up (lavapipe JITs shaders on first draw),
// median / p10 / p90, and the ratio to `flat` measured in the same run — the lecture's cost claims.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "request/args.h"
#include "app/commands.h"
#include "request/gpu_session.h"
#include "request/render_request.h"
#include "request/scene_builder.h"
#include "core/error.h"
#include "core/ray_tracer.h"
#include "gpu/gpu_timer.h"
#include "io/atomic_file.h"
#include "render/trace_geometry.h"

namespace wrinkle::app {

using namespace request; // the flags, the scene they describe and the session they open

namespace {
constexpr const char* kBenchHelp = R"(usage: wrinkle bench [options]

Times each mode on the GPU (timestamp queries around clear + draws; no readback), after warm-up frames.
Prints median, p10 and p90 milliseconds per frame and the ratio of each median to flat's, all from one run.

  --modes A,B,...        modes to time (default flat,vertex,fragment,bump,normalmap-object,normalmap-tangent;
                         flat is always timed first as the floor)
  --brdf NAME            blinn-phong (default), cook-torrance, or both
  --variant NAME         time a wrong-way variant instead (modes it does not apply to are skipped)
  --size WxH             target size (default 1024x1024)
  --frames N             timed frames per mode (default 200)
  --warmup N             untimed frames per mode first (default 10)
  --bounces N, --samples N   raytrace's mirror bounces, pathtrace's paths per pixel (per frame)
  --light-counts A,B,... also time each lit mode under A, B, ... punctual lights (1..8: point, spot and
                         directional lights in turn around the scene, KHR_lights_punctual units), interleaved
                         with the scene's own lighting in the same run
  --json FILE            also write the results as JSON
  --pom-steps MIN,MAX    the parallax modes' layers (default 8,32); e.g. --modes parallax,parallax-steep,
                         parallax-occlusion times the family against flat
  --specular-aa A,B,...  none (default), toksvig, kaplanyan: the normal-mapped modes' specular anti-aliasing,
                         each timed in the same run (the other modes draw without it, once)

raytrace also prints rays per second: the rays the CPU reference tracer casts for the same image (primary,
shadow and bounce rays, core/ray_tracer.h), over the GPU's median frame time.
)";

struct Result {
    std::string mode, brdf;
    std::string specularAa = "none";
    int lights = 0; // 0: the scene's own lighting
    double median = 0, p10 = 0, p90 = 0;
    uint64_t fragments = 0;
    uint64_t rays = 0; // raytrace: per frame
};

// The rays one raytrace frame casts, counted by the CPU tracer that mirrors the GPU's (same scene, size).
uint64_t raysPerFrame(const render::Scene& scene, const render::DrawSettings& settings, glm::ivec2 size) {
    if (settings.mode != "raytrace") return 0;
    TraceScene traced = render::makeTraceScene(scene);
    TraceOptions options;
    options.brdf = settings.brdf;
    options.bounces = settings.bounces;
    options.shadows = settings.variant != "no-shadows";
    options.normalMaps = settings.variant != "ignore-normalmap";
    TraceStats stats;
    traceImage(traced, size.x, size.y, options, &stats);
    return stats.rays;
}

double percentile(std::vector<double> values, double p) {
    std::sort(values.begin(), values.end());
    double index = p * double(values.size() - 1);
    std::size_t lo = std::size_t(index), hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (values[hi] - values[lo]) * (index - double(lo));
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream stream(text);
    for (std::string item; std::getline(stream, item, ',');)
        if (!item.empty()) out.push_back(item);
    return out;
}
// Warm-up frames, then `frames` timed ones: r's median, p10, p90 and fragment count.
void timeDraws(render::Renderer& renderer, gpu::RenderTarget& target, gpu::GpuTimer& timer, const render::Scene& scene,
               const render::DrawSettings& settings, int warmup, int frames, bool progress, Result& r) {
    for (int i = 0; i < warmup; ++i) renderer.drawFrame(target, scene, settings, nullptr, false);
    std::vector<double> times;
    for (int i = 0; i < frames; ++i) {
        renderer.drawFrame(target, scene, settings, &timer, false);
        times.push_back(timer.milliseconds());
        if (progress && (i % 10 == 0 || i + 1 == frames))
            std::fprintf(stderr, "\r%-20s %-14s %5d/%d", r.mode.c_str(), r.brdf.c_str(), i + 1, frames);
    }
    r.median = percentile(times, 0.5);
    r.p10 = percentile(times, 0.1);
    r.p90 = percentile(times, 0.9);
    r.fragments = timer.fragmentInvocations().value_or(0);
}

// `count` lights on a ring around the scene, each type in turn, bright enough to see at the default view.
std::vector<PunctualLight> benchLights(int count) {
    std::vector<PunctualLight> lights;
    for (int i = 0; i < count; ++i) {
        const float a = 6.2831853f * float(i) / 8.0f;
        PunctualLight l;
        l.type = i % 3 == 0 ? LightType::Point : i % 3 == 1 ? LightType::Spot : LightType::Directional;
        l.position = {3.0f * std::cos(a), 2.5f, 3.0f * std::sin(a) + 1.0f};
        l.direction = glm::normalize(-l.position);
        l.intensity = l.type == LightType::Directional ? 1.0f : 12.0f;
        l.outerConeAngle = 0.6f;
        l.innerConeAngle = 0.3f;
        l.range = 20.0f;
        lights.push_back(l);
    }
    return lights;
}
} // namespace

int runBench(const std::vector<std::string>& argv) {
    for (const auto& a : argv)
        if (a == "--help" || a == "-h") {
            std::printf("%s\n%s\n%s", kBenchHelp, sceneOptionsHelp(), gpuOptionsHelp());
            return 0;
        }
    std::set<std::string> options = renderOptionNames();
    options.insert({"modes", "frames", "warmup", "json", "light-counts"});
    Args args(argv, renderSwitchNames(), options);
    std::vector<std::string> modes =
        splitList(args.get("modes", "flat,vertex,fragment,bump,normalmap-object,normalmap-tangent"));
    auto valid = render::modeNames();
    for (const auto& m : modes)
        if (std::find(valid.begin(), valid.end(), m) == valid.end())
            throw UsageError("unknown mode '" + m + "' in --modes; valid: " + joinChoices(valid));
    modes.erase(std::remove(modes.begin(), modes.end(), "flat"), modes.end());
    modes.insert(modes.begin(), "flat");
    std::string brdfChoice = args.getChoice("brdf", "blinn-phong", {"blinn-phong", "cook-torrance", "both"});
    std::vector<std::string> brdfs =
        brdfChoice == "both" ? std::vector<std::string>{"blinn-phong", "cook-torrance"} : std::vector{brdfChoice};
    std::string variant = args.getChoice("variant", "none", render::variantNames());
    std::vector<render::SpecularAa> specularAas;
    for (const auto& name : splitList(args.get("specular-aa", "none"))) try {
            specularAas.push_back(render::parseSpecularAa(name));
        } catch (const Error& e) {
            throw UsageError(std::string("--specular-aa: ") + e.what());
        }
    if (specularAas.empty()) specularAas.push_back(render::SpecularAa::None);
    glm::ivec2 size = args.getSize("size", {1024, 1024}, 1 << 16);
    int frames = args.getInt("frames", 200, 1, 1000000);
    int warmup = args.getInt("warmup", 10, 0, 100000);
    render::Scene scene = buildScene(args, SceneReads{}, float(size.x) / float(size.y));
    std::vector<int> lightCounts{0};
    for (const auto& item : splitList(args.get("light-counts", ""))) {
        int n = 0;
        try {
            n = std::stoi(item);
        } catch (const std::exception&) {
        }
        if (n < 1 || n > kMaxLights) throw UsageError("--light-counts: each count must be 1.." + std::to_string(kMaxLights));
        lightCounts.push_back(n);
    }
    const std::vector<PunctualLight> ownLights = scene.lights;

    auto session = openRenderSession(args);
    gpu::RenderTarget& target = session->target({uint32_t(size.x), uint32_t(size.y), gpu::ColorEncoding::Srgb8,
                                                 VK_SAMPLE_COUNT_1_BIT});
    gpu::GpuTimer& timer = session->timer();
    bool progress = isatty(STDERR_FILENO) != 0;
    std::vector<Result> results;
    std::size_t triangles = 0;
    for (const auto& o : scene.objects) triangles += o.mesh->triangleCount();

    for (const auto& mode : modes) {
        for (const auto& brdfName : brdfs) {
            if (!render::findMode(mode).lit && brdfName != brdfs[0]) continue;
            render::DrawSettings settings{mode, render::parseBrdf(brdfName), "none"};
            settings.pomSteps = parallaxStepsFlag(args);
            const render::VariantInfo* v = nullptr;
            try {
                v = render::findVariant(variant, mode);
            } catch (const Error&) {
                continue; // the variant does not apply to this mode
            }
            if (v != nullptr) settings.variant = variant;
            settings.bounces = args.getInt("bounces", 2, 0, 16);
            settings.samples = args.getInt("samples", 16, 1, 1 << 16);
            for (render::SpecularAa aa : specularAas) {
                if (aa != specularAas[0] && !render::takesSpecularAa(render::findMode(mode))) continue;
                settings.specularAa = aa;
                for (int lights : lightCounts) {
                    if (lights > 0 && !render::findMode(mode).lit) continue;
                    scene.lights = lights > 0 ? benchLights(lights) : ownLights;
                    Result r{mode, render::findMode(mode).lit ? brdfName : "-",
                             render::takesSpecularAa(render::findMode(mode)) ? render::specularAaName(aa) : "-",
                             lights};
                    timeDraws(session->renderer(), target, timer, scene, settings, warmup, frames, progress, r);
                    r.rays = raysPerFrame(scene, settings, size);
                    results.push_back(r);
                }
            }
        }
    }
    if (progress) std::fprintf(stderr, "\r%60s\r", "");

    double floor = results.front().median;
    std::printf("wrinkle bench: %dx%d, %zu triangles, %d frames after %d warm-up, on %s\n", size.x, size.y, triangles,
                frames, warmup, session->deviceName().c_str());
    std::printf("%-20s %-14s %-10s %6s %10s %10s %10s %9s %12s %10s\n", "mode", "brdf", "spec. AA", "lights",
                "median ms", "p10 ms", "p90 ms", "vs flat", "fragments", "Mrays/s");
    for (const auto& r : results) {
        std::printf("%-20s %-14s %-10s %6s %10.3f %10.3f %10.3f %8.2fx %12llu", r.mode.c_str(), r.brdf.c_str(),
                    r.specularAa.c_str(),
                    r.lights > 0 ? std::to_string(r.lights).c_str() : "scene", r.median, r.p10, r.p90, r.median / floor,
                    (unsigned long long)r.fragments);
        if (r.rays != 0) std::printf(" %10.2f", double(r.rays) / (r.median * 1e-3) / 1e6);
        std::printf("\n");
    }

    if (auto path = args.get("json")) {
        std::ostringstream json;
        json << "{\"device\": \"" << session->deviceName() << "\", \"width\": " << size.x
             << ", \"height\": " << size.y << ", \"triangles\": " << triangles << ", \"frames\": " << frames
             << ", \"warmup\": " << warmup << ", \"results\": [";
        for (std::size_t i = 0; i < results.size(); ++i) {
            const auto& r = results[i];
            json << (i ? ", " : "") << "{\"mode\": \"" << r.mode << "\", \"brdf\": \"" << r.brdf
                 << "\", \"specular_aa\": \"" << r.specularAa << "\", \"lights\": " << r.lights << ", \"median_ms\": " << r.median << ", \"p10_ms\": " << r.p10
                 << ", \"p90_ms\": " << r.p90 << ", \"ratio_to_flat\": " << r.median / floor
                 << ", \"fragments\": " << r.fragments << ", \"rays_per_frame\": " << r.rays << "}";
        }
        json << "]}\n";
        io::TemporaryFile file(*path);
        std::ofstream(file.path()) << json.str();
        file.commit();
    }
    return validationExitStatus(*session, "bench");
}

} // namespace wrinkle::app
