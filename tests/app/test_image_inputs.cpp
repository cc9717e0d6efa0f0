// JPEG inputs as a user gives them to the real binary: decoded without loading the OpenImageIO module
// (seen in the dynamic loader's own log), and a broken one refused with one line, exit 1, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "io/image_io.h"
#include "support/test_env.h"

namespace wrinkle {
namespace {

namespace fs = std::filesystem;

fs::path data(const std::string& name) { return test::sourceDir() / "tests" / "io" / "data" / name; }

// Runs wrinkle with LD_DEBUG=files: ld.so then names every library it loads, dlopen'ed modules included.
test::CliRun withLoaderLog(const std::string& arguments) {
    test::CliRun r;
    r.code = test::runCommand("LD_DEBUG=files " + test::quoted(test::wrinkleBinary()) + " " + arguments, &r.output);
    return r;
}

TEST(ImageInputs, JpegHeightMapsNeverLoadTheOpenImageIoModule) {
    auto dir = test::outputDir("ImageInputs_module");
    test::CliRun jpeg = withLoaderLog("height2normal " + test::quoted(data("grey.jpg")) + " " +
                                      test::quoted(dir / "from_jpeg.png"));
    EXPECT_EQ(jpeg.code, 0) << jpeg.output;
    EXPECT_NE(jpeg.output.find("libturbojpeg"), std::string::npos); // the log is there to be read
    EXPECT_EQ(jpeg.output.find("libwrinkle_oiio"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "from_jpeg.png"));
    // twin: a TIFF height map goes through the module, and the log shows it
    io::writeImage(dir / "height.tif", io::readImage8(data("grey.jpg")));
    test::CliRun tiff = withLoaderLog("height2normal " + test::quoted(dir / "height.tif") + " " +
                                      test::quoted(dir / "from_tiff.png"));
    EXPECT_EQ(tiff.code, 0) << tiff.output;
    EXPECT_NE(tiff.output.find("libwrinkle_oiio"), std::string::npos);
}

TEST(ImageInputs, CorruptJpegIsOneLineExitOneAndNothingWritten) {
    auto dir = test::outputDir("ImageInputs_corrupt");
    for (const char* name : {"corrupt.jpg", "cmyk.jpg"}) {
        test::CliRun r = test::runWrinkle("height2normal " + test::quoted(data(name)) + " " + test::quoted(dir / "n.png"));
        EXPECT_EQ(r.code, 1) << r.output;
        EXPECT_NE(r.output.find(data(name).string() + ": "), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output; // one line
        EXPECT_TRUE(fs::is_empty(dir)) << name;
    }
    // twin: the intact file of the same picture converts
    EXPECT_EQ(test::runWrinkle("height2normal " + test::quoted(data("restart.jpg")) + " " + test::quoted(dir / "n.png")).code, 0);
    EXPECT_TRUE(fs::exists(dir / "n.png"));
}

} // namespace
} // namespace wrinkle
