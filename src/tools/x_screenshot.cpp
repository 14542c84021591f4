// x_screenshot OUT.png [--window NAME_PART]: the X display's root window (or the largest window whose name contains
// NAME_PART: rviz has small ones named so too) as a PNG, e.g. rviz under Xvfb for docs/ (scripts/rviz_screenshot).
// Exit 1 without a display or such a window.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <cstdio>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <string>

namespace {

long area(Display* d, Window w) {
  XWindowAttributes a;
  return XGetWindowAttributes(d, w, &a) && a.map_state == IsViewable ? static_cast<long>(a.width) * a.height : 0;
}

// The largest viewable window under w whose name contains part, in *best (kept when none is larger).
void findWindow(Display* d, Window w, const std::string& part, Window* best) {
  char* name = nullptr;
  if (XFetchName(d, w, &name) && name) {
    const bool hit = std::string(name).find(part) != std::string::npos;
    XFree(name);
    if (hit && area(d, w) > (*best ? area(d, *best) : 0)) *best = w;
  }
  Window root, parent, *children = nullptr;
  unsigned n = 0;
  if (!XQueryTree(d, w, &root, &parent, &children, &n)) return;
  for (unsigned k = 0; k < n; ++k) findWindow(d, children[k], part, best);
  if (children) XFree(children);
}

cv::Mat grab(Display* d, Window w) {
  XWindowAttributes a;
  XGetWindowAttributes(d, w, &a);
  XImage* img = XGetImage(d, w, 0, 0, a.width, a.height, AllPlanes, ZPixmap);
  if (!img) return {};
  cv::Mat out(a.height, a.width, CV_8UC3);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const unsigned long p = XGetPixel(img, x, y);
      out.at<cv::Vec3b>(y, x) = {static_cast<uchar>(p & img->blue_mask), static_cast<uchar>((p & img->green_mask) >> 8),
                                 static_cast<uchar>((p & img->red_mask) >> 16)};
    }
  XDestroyImage(img);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 && !(argc == 4 && !std::strcmp(argv[2], "--window"))) {
    std::fprintf(stderr, "usage: x_screenshot OUT.png [--window NAME_PART]\n");
    return 2;
  }
  Display* d = XOpenDisplay(nullptr);
  if (!d) return std::fprintf(stderr, "x_screenshot: cannot open the display (DISPLAY unset?)\n"), 1;
  Window w = DefaultRootWindow(d);
  if (argc == 4) {
    w = 0;
    findWindow(d, DefaultRootWindow(d), argv[3], &w);
    if (!w) return std::fprintf(stderr, "x_screenshot: no window named like '%s'\n", argv[3]), XCloseDisplay(d), 1;
  }
  const cv::Mat img = grab(d, w);
  XCloseDisplay(d);
  if (img.empty() || !cv::imwrite(argv[1], img)) return std::fprintf(stderr, "x_screenshot: could not grab or write %s\n", argv[1]), 1;
  std::printf("x_screenshot: %s (%dx%d)\n", argv[1], img.cols, img.rows);
  return 0;
}
