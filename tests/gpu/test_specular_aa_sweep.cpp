// Beyond the lecture: the README's specular anti-aliasing table — each method's error against the 16x16-supersampled
// reference of the same frame (mean |error| and FLIP), and the temporal shimmer over a slowly rotating sequence:
// its mean change from frame to frame beside the supersampled sequence's own, and how far that change is from the
// reference's (specular_aa.csv in the test's output folder, the README's table). On the sphere and the plane, both
// BRDFs, 128² frames from 2048² references. A measurement, not a CI test: DISABLED_ (about 45 s of lavapipe, run
// with --gtest_also_run_disabled_tests --gtest_filter='SpecularAaSweep.*'); test_specular_aa.cpp holds the claims
// at 64².
#include <cstdio>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "gpu/specular_aa_scenes.h"
#include "io/contact_sheet.h"
#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle::test {

using SpecularAaSweep = SpecularAaTest;

TEST_F(SpecularAaSweep, DISABLED_ErrorAndShimmerAgainstSupersampling) {
    const int frames = 6;
    const float degreesPerFrame = 0.5f;
    auto dir = outputDir("SpecularAaSweep");
    std::ofstream csv(dir / "specular_aa.csv");
    std::vector<io::LabelledImage> sheet; // the README's picture: the fine map, Blinn-Phong, frame 0
    csv << "case,method,mean_abs,flip,change,reference_change,change_error,pixels\n";
    // fine: a noise bump is about half a pixel (Toksvig's case); moderate: about two pixels, a sharper lobe.
    struct Map {
        const char* name;
        float repeats, strength, shininess, roughness;
    };
    for (const Map& map : {Map{"fine", 24.0f, 2.0f, 192.0f, 0.2f}, Map{"moderate", 12.0f, 4.0f, 512.0f, 0.1f}})
    for (bool plane : {false, true}) {
        for (Brdf brdf : {Brdf::BlinnPhong, Brdf::CookTorrance}) {
            SpecularAaCase c;
            c.plane = plane;
            c.imageSize = 128;
            c.repeats = map.repeats;
            c.strength = map.strength;
            c.shininess = map.shininess;
            c.roughness = map.roughness;
            std::vector<Image8> refs;
            for (int f = 0; f < frames; ++f) {
                c.rotationDegrees = degreesPerFrame * float(f);
                refs.push_back(reference(c, brdf));
            }
            const std::string name =
                std::string(map.name) + "-" + (plane ? "plane" : "sphere") + "-" + render::brdfName(brdf);
            io::writeImage(dir / (name + "-reference.png"), refs[0]);
            const bool pictured = std::string(map.name) == "fine" && brdf == Brdf::BlinnPhong;
            if (pictured) sheet.push_back({std::string(plane ? "plane" : "sphere") + ": 16x16 supersampled", refs[0]});
            double refChange = 0.0;
            for (int f = 1; f < frames; ++f) refChange += frameChange(refs[f - 1], refs[f]) / (frames - 1);
            for (const AaMethod& method : aaMethods()) {
                double error = 0.0, flip = 0.0, change = 0.0, flicker = 0.0;
                long long pixels = 0;
                Image8 previous;
                for (int f = 0; f < frames; ++f) {
                    c.rotationDegrees = degreesPerFrame * float(f);
                    Image8 image = draw(c, brdf, method);
                    if (f == 0) io::writeImage(dir / (name + "-" + method.label + ".png"), image);
                    if (f == 0 && pictured) sheet.push_back({method.label, image});
                    AaError e = aaError(refs[f], image);
                    error += e.metrics.meanAbs / frames;
                    flip += e.flip / frames;
                    pixels = e.metrics.pixels;
                    if (f > 0) {
                        change += frameChange(previous, image) / (frames - 1);
                        flicker += changeError(previous, image, refs[f - 1], refs[f]) / (frames - 1);
                    }
                    previous = image;
                }
                std::printf("%-20s %-26s error %6.3f flip %.4f change %6.3f (reference %6.3f) off it %6.3f, %lld px\n",
                            name.c_str(), method.label.c_str(), error, flip, change, refChange, flicker, pixels);
                csv << name << "," << method.label << "," << error << "," << flip << "," << change << ","
                    << refChange << "," << flicker << "," << pixels << "\n";
                EXPECT_GT(pixels, 128 * 128 / 4) << name;
            }
        }
    }
    io::writeImage(dir / "specular-aa.png", io::composeContactSheet(sheet, 5));
}

} // namespace wrinkle::test
