// run_both (engine/parallel.hpp): the two halves of a rebuild's parallel parts run on the two
// threads when asked and when there are two, one after the other otherwise, and an exception from
// either comes out of the call (first()'s when both throw), never out of a parallel region.
#include <gtest/gtest.h>
#include <omp.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "engine/parallel.hpp"

namespace shearbox::test {
namespace {

TEST(RunBoth, TogetherOnTwoThreadsApartInOrder) {
  omp_set_num_threads(2);
  int first_thread = -1, second_thread = -1;
  run_both(true, [&] { first_thread = omp_get_thread_num(); }, [&] { second_thread = omp_get_thread_num(); });
  EXPECT_EQ(first_thread, 0);
  EXPECT_EQ(second_thread, 1);
  std::vector<int> order;
  run_both(false, [&] { order.push_back(1); }, [&] { order.push_back(2); });
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
  omp_set_num_threads(1);
  order.clear();
  run_both(true, [&] { order.push_back(1); }, [&] { order.push_back(2); });  // one thread: in order
  EXPECT_EQ(order, (std::vector<int>{1, 2}));
  omp_set_num_threads(omp_get_num_procs());
}

TEST(RunBoth, AnExceptionComesOutFirstsWhenBothThrow) {
  omp_set_num_threads(2);
  for (bool together : {true, false}) {
    bool first_ran = false;
    try {
      run_both(together, [&] { first_ran = true; }, [] { throw std::runtime_error("second"); });
      ADD_FAILURE() << "no exception, together = " << together;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "second");
      EXPECT_TRUE(first_ran);  // the other half still ran
    }
    try {
      run_both(together, [] { throw std::runtime_error("first"); }, [] { throw std::runtime_error("second"); });
      ADD_FAILURE() << "no exception, together = " << together;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "first");
    }
  }
  omp_set_num_threads(omp_get_num_procs());
}

}  // namespace
}  // namespace shearbox::test
